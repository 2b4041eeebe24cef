// 01_blinker.spec -- the smallest useful spec.
//
// A light must be on infinitely often and off infinitely often. No environment.
// Try:  specc check examples/01_blinker.spec
//       specc synth examples/01_blinker.spec

spec blinker;
sys light: bool;                       // a system (output) variable

guarantee initially !light;            // the first state
guarantee always eventually light;     // infinitely often on ...
guarantee always eventually !light;    // ... and infinitely often off
