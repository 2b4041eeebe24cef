"""C test and benchmark drivers for generated strategies (used by tests and bench/, not by
``specc compile``).

Each driver embeds its own copy of the strategy as plain arrays (an oracle independent of the
generated lookup code: linear scans, no keys) and exercises the generated ABI:

- ``fuzz_driver``: N calls of init/step on several states with random inputs (valid successors,
  random in-domain values, out-of-range values, NULL pointers, zeroed and garbage states);
  checks every return code, every output and the goal against the oracle, and that a rejected
  call changes neither the state nor the outputs. Prints counts; exit 1 on any mismatch.
- ``bench_driver``: a precomputed random walk through the strategy, then timed step calls.
"""

from __future__ import annotations

import os
import shlex
import subprocess

from specc.emit.c import _array, c_int
from specc.emit.table import Table

STRICT = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic")
SANITIZE = ("-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer")


def cc() -> list[str]:
    return shlex.split(os.environ.get("CC", "cc"))


def _oracle(t: Table, cname: str) -> str:
    ni, no, n = len(t.inputs), len(t.outputs), t.n_nodes
    succ = t.succ.tolist()
    succ_in = t.node_inputs[succ].reshape(-1).tolist() if succ else []
    first, init_nodes = set(), []
    for s in t.initial.tolist():
        k = tuple(t.node_inputs[s].tolist())
        if k not in first:
            first.add(k)
            init_nodes.append(s)
    init_in = t.node_inputs[init_nodes].reshape(-1).tolist() if init_nodes else []
    lo = [v.domain.start for v in t.inputs]
    hi = [v.domain.stop - 1 for v in t.inputs]
    return "\n".join(
        [
            f"#define NI {ni}",
            f"#define NO {no}",
            f"#define NN {n}u",
            f"#define NE {len(succ)}u",
            f"#define NINIT {len(init_nodes)}u",
            f"#define INIT(s, i, o) specc_{cname}_init(s, i, o)",
            f"#define STEP(s, i, o) specc_{cname}_step(s, i, o)",
            f"#define GOAL(s) specc_{cname}_goal(s)",
            f"typedef specc_{cname}_state state_t;",
            f"static const int32_t o_lo[NI + 1] = {{{', '.join([c_int(x) for x in lo] + ['0'])}}};",
            f"static const int32_t o_hi[NI + 1] = {{{', '.join([c_int(x) for x in hi] + ['0'])}}};",
            f"static const uint32_t o_start[NN + 1] = {{\n{_array(t.succ_start.tolist(), 16, 'u')}}};",
            f"static const uint32_t o_next[NE + 1] = {{\n{_array(succ + [0], 16, 'u')}}};",
            f"static const int32_t o_succ_in[NE * NI + 1] = {{\n{_array(succ_in + [0], 16)}}};",
            f"static const int32_t o_out[NN * NO + 1] = {{\n"
            f"{_array(t.node_outputs.reshape(-1).tolist() + [0], 16)}}};",
            f"static const int32_t o_goal[NN + 1] = {{\n{_array(t.goal.tolist() + [0], 32)}}};",
            f"static const uint32_t o_init_node[NINIT + 1] = {{\n{_array(init_nodes + [0], 16, 'u')}}};",
            f"static const int32_t o_init_in[NINIT * NI + 1] = {{\n{_array(init_in + [0], 16)}}};",
        ]
    )


_FUZZ_MAIN = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static uint64_t xorshift(void) { rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17; return rng; }
static uint32_t below(uint32_t n) { return n ? (uint32_t)(xorshift() % n) : 0u; }

#define NSTATES 4
static unsigned long mismatches = 0;
static void fail(const char *what, unsigned long call) {
    if (mismatches++ < 20) fprintf(stderr, "mismatch at call %lu: %s\n", call, what);
}

static int in_domain(const int32_t *x) {
    int i;
    for (i = 0; i < NI; ++i) if (x[i] < o_lo[i] || x[i] > o_hi[i]) return 0;
    return 1;
}
static int same_inputs(const int32_t *a, const int32_t *b) {
    int i;
    for (i = 0; i < NI; ++i) if (a[i] != b[i]) return 0;
    return 1;
}
static void random_inputs(int32_t *x, int mode) {
    int i;
    for (i = 0; i < NI; ++i) {
        int64_t lo = o_lo[i], hi = o_hi[i];
        x[i] = (int32_t)(lo + (int64_t)(xorshift() % (uint64_t)(hi - lo + 1)));
    }
    if (mode && NI > 0) {
        int k = (int)below(NI);
        switch (below(5)) {
        case 0: if (o_lo[k] > INT32_MIN) x[k] = o_lo[k] - 1; break;
        case 1: if (o_hi[k] < INT32_MAX) x[k] = o_hi[k] + 1; break;
        case 2: x[k] = INT32_MIN; break;
        case 3: x[k] = INT32_MAX; break;
        default: x[k] = (int32_t)(uint32_t)xorshift(); break;
        }
    }
}

int main(int argc, char **argv) {
    unsigned long calls = argc > 1 ? strtoul(argv[1], NULL, 10) : 1000000ul, c;
    unsigned long counts[6] = {0, 0, 0, 0, 0, 0};
    state_t st[NSTATES];
    long node[NSTATES];  /* oracle node, -1 not initialised, -2 unknown (garbage state) */
    int32_t in[NI + 1], out[NO + 1], sentinel[NO + 1];
    int s, i;
    if (argc > 2) rng = strtoull(argv[2], NULL, 10) | 1u;
    memset(st, 0, sizeof st);
    for (s = 0; s < NSTATES; ++s) node[s] = -1;
    for (i = 0; i < NO + 1; ++i) sentinel[i] = (int32_t)0x7EADBEEF;
    for (c = 0; c < calls; ++c) {
        uint32_t r = below(1000);
        int rc, want, is_init = 0;
        long next = -1;
        state_t before;
        s = (int)below(NSTATES);
        if (r < 2) {  /* NULL pointers */
            rc = STEP(NULL, in, out);
            if (rc != SPECC_E_NULL) fail("NULL state", c);
            rc = INIT(NULL, in, out);
            if (rc != SPECC_E_NULL) fail("NULL state (init)", c);
            counts[SPECC_E_NULL] += 2;
            continue;
        }
        if (r < 6) { memset(&st[s], 0, sizeof st[s]); node[s] = -1; }
        else if (r < 9) {  /* garbage state: any documented code, no UB */
            uint32_t w0 = (uint32_t)xorshift(), w1 = (uint32_t)xorshift();
            memcpy((char *)&st[s], &w0, 4); memcpy((char *)&st[s] + 4, &w1, 4);
            random_inputs(in, 0);
            rc = STEP(&st[s], in, out);
            if (rc < 0 || rc > 4) fail("garbage state: undocumented code", c);
            node[s] = -2;
            counts[rc]++;
            continue;
        }
        if (node[s] == -2 || r < 40) {  /* init */
            is_init = 1;
            if (NINIT > 0 && below(2) == 0) memcpy(in, &o_init_in[below(NINIT) * NI], sizeof(int32_t) * NI);
            else random_inputs(in, below(4) == 0);
        } else if (node[s] >= 0 && o_start[node[s] + 1] > o_start[node[s]] && r < 700) {
            uint32_t e = o_start[node[s]] + below(o_start[node[s] + 1] - o_start[node[s]]);
            memcpy(in, &o_succ_in[e * NI], sizeof(int32_t) * NI);
        } else {
            random_inputs(in, r >= 900);
        }
        /* the oracle */
        if (!is_init && node[s] == -1) want = SPECC_E_UNINIT;
        else if (!in_domain(in)) want = SPECC_E_DOMAIN;
        else {
            uint32_t k;
            want = SPECC_E_ASSUMPTION;
            if (is_init) {
                for (k = 0; k < NINIT; ++k) if (same_inputs(&o_init_in[k * NI], in)) { next = (long)o_init_node[k]; want = SPECC_OK; break; }
            } else {
                for (k = o_start[node[s]]; k < o_start[node[s] + 1]; ++k)
                    if (same_inputs(&o_succ_in[k * NI], in)) { next = (long)o_next[k]; want = SPECC_OK; break; }
            }
        }
        memcpy(out, sentinel, sizeof out);
        before = st[s];
        rc = is_init ? INIT(&st[s], in, out) : STEP(&st[s], in, out);
        if (rc != want) { fail(is_init ? "init return code" : "step return code", c); continue; }
        counts[rc]++;
        if (rc == SPECC_OK) {
            node[s] = next;
            for (i = 0; i < NO; ++i) if (out[i] != o_out[next * NO + i]) fail("output", c);
            if (GOAL(&st[s]) != o_goal[next]) fail("goal", c);
        } else {
            if (memcmp(&before, &st[s], sizeof before) != 0) fail("state changed on error", c);
            if (memcmp(out, sentinel, sizeof out) != 0) fail("outputs changed on error", c);
        }
    }
    printf("calls %lu ok %lu null %lu domain %lu assumption %lu uninit %lu mismatches %lu\n",
           calls, counts[0], counts[1], counts[2], counts[3], counts[4], mismatches);
    return mismatches ? 1 : 0;
}
"""

_BENCH_MAIN = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static uint64_t rng = 0x2545F4914F6CDD1Dull;
static uint64_t xorshift(void) { rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17; return rng; }

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static double cpu(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
    unsigned long len = argc > 1 ? strtoul(argv[1], NULL, 10) : (1ul << 20), i;
    double seconds = argc > 2 ? atof(argv[2]) : 1.0;
    int32_t *trace = malloc(sizeof(int32_t) * (NI + 1) * len);
    int32_t out[NO + 1];
    state_t st;
    long node;
    unsigned long calls = 0, reps = 0, inits = 0;
    uint64_t check = 0;
    double t0, t1, c0, c1;
    if (!trace || NINIT == 0) { fprintf(stderr, "no trace\n"); return 2; }
    /* a random walk: entry [0] = 1 for init, then the inputs */
    node = -1;
    for (i = 0; i < len; ++i) {
        int32_t *e = &trace[i * (NI + 1)];
        if (node < 0 || o_start[node + 1] == o_start[node]) {
            uint32_t k = (uint32_t)(xorshift() % NINIT);
            e[0] = 1; memcpy(e + 1, &o_init_in[k * NI], sizeof(int32_t) * NI);
            node = (long)o_init_node[k];
        } else {
            uint32_t k = o_start[node] + (uint32_t)(xorshift() % (o_start[node + 1] - o_start[node]));
            e[0] = 0; memcpy(e + 1, &o_succ_in[k * NI], sizeof(int32_t) * NI);
            node = (long)o_next[k];
        }
    }
    memset(&st, 0, sizeof st);
    t0 = now();
    c0 = cpu();
    do {
        for (i = 0; i < len; ++i) {
            const int32_t *e = &trace[i * (NI + 1)];
            int rc = e[0] ? INIT(&st, e + 1, out) : STEP(&st, e + 1, out);
            if (rc != SPECC_OK) { fprintf(stderr, "unexpected rc %d at %lu\n", rc, i); return 1; }
            check += (uint64_t)(uint32_t)out[0];
            inits += (unsigned long)e[0];
        }
        calls += len;
        reps++;
        t1 = now();
    } while (t1 - t0 < seconds);
    c1 = cpu();
    printf("{\"calls\": %lu, \"inits\": %lu, \"seconds\": %.6f, \"cpu_seconds\": %.6f, "
           "\"calls_per_second\": %.1f, \"calls_per_cpu_second\": %.1f, \"check\": %llu}\n",
           calls, inits, t1 - t0, c1 - c0, (double)calls / (t1 - t0), (double)calls / (c1 - c0),
           (unsigned long long)check);
    free(trace);
    return 0;
}
"""


def fuzz_driver(t: Table, cname: str) -> str:
    return f'#include "{cname}.h"\n' + _oracle(t, cname) + _FUZZ_MAIN


def bench_driver(t: Table, cname: str) -> str:
    return (
        "#define _POSIX_C_SOURCE 199309L\n"
        + f'#include "{cname}.h"\n'
        + _oracle(t, cname)
        + _BENCH_MAIN
    )


def build(sources, exe, flags=(), include=()) -> subprocess.CompletedProcess:
    cmd = (
        cc()
        + list(flags)
        + [f"-I{d}" for d in include]
        + [str(s) for s in sources]
        + ["-o", str(exe)]
    )
    return subprocess.run(cmd, capture_output=True, text=True)
