// Unrealizable variant of examples/02_request_grant.spec (for tests of `specc why`): a second guarantee forbids granting while a request is raised.
// 02_request_grant.spec -- react to the environment: every request is granted.
//
// "always (req -> eventually grant)" is not GR(1) as written (specc check says so and
// suggests this rewrite): a flag remembers an open request until the grant.

spec request_grant;
env req: bool;                         // an environment (input) variable
sys grant: bool;
sys open: bool;                        // an unanswered request exists

guarantee initially !open;
// turn order: the environment sets req', then the system answers with grant' (seeing req')
guarantee book: always open' <-> ((open || req') && !grant');
guarantee answered: always eventually !open;
guarantee not_while_asked: always req' -> !grant';
guarantee no_spurious: always grant' -> (open || req');
