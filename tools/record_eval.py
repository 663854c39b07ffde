#!/usr/bin/env python3
"""Records `agebot eval --json` on every bundled robot and part at several states.

Used to check that a refactoring of `agebot eval` leaves its output byte-for-byte as it was:
`tools/record_eval.py BINARY OUT.json` runs BINARY on each request and writes the requests with
their stdout, stderr and exit status; `tests/eval_facade.rs` keeps their fingerprints
(`AGEBOT_BLESS=1 cargo test --test eval_facade` rewrites them from this list of requests).
"""
import json, re, subprocess, sys

ROBOTS = ["robots/agebot.yaml", "robots/agebot-2scara.yaml", "robots/five-bar.yaml",
          "robots/hexaglide.yaml", "robots/panda.yaml", "robots/puma560.yaml",
          "robots/rus-wrist.yaml", "robots/ur5.yaml", "robots/ur5.urdf",
          # Added after the facade (recorded with the binary of their time, not of before it):
          "robots/delta.yaml", "robots/linear-delta.yaml", "robots/3rrr.yaml"]


def run(binary, args):
    p = subprocess.run([binary, "eval", *args], capture_output=True, text=True)
    return {"args": args, "stdout": p.stdout, "stderr": p.stderr, "rc": p.returncode}


def unit(token):
    """A value of a description: a number, or an angle with its unit (`17deg`)."""
    import math
    t = token.strip()
    for suffix, scale in (("deg", math.pi / 180), ("°", math.pi / 180), ("rad", 1.0)):
        if t.endswith(suffix):
            return float(t[: -len(suffix)]) * scale
    return float(t)


def csv(v):
    return ",".join(repr(float(x)) for x in v)


def requests(binary):
    """Yields the argument lists, learning each part's kind and size from the binary."""
    for robot in ROBOTS:
        first = run(binary, [robot, "--q", "0", "--json"])
        m = re.search(r"several parts \((.*)\)", first["stderr"])
        parts = re.findall(r"`([^`]+)`", m.group(1)) if m else [None]
        for part in parts:
            sel = [robot] + (["--part", part] if part else [])
            probe = run(binary, sel + ["--q", "0", "--json"])
            if probe["rc"] == 0:  # a part of one joint
                n, parallel = 1, json.loads(probe["stdout"])["kind"] == "parallel"
            else:
                n = int(re.search(r"the part has (\d+)", probe["stderr"]).group(1))
                parallel = "actuated" in probe["stderr"]
            yield sel + ["--q", "0"]  # a wrong-length request: its message
            if not parallel:
                q = [0.1 * (k + 1) * (-1) ** k for k in range(n)]
                qd = [0.2 - 0.05 * k for k in range(n)]
                qdd = [0.3 * (-1) ** k + 0.01 * k for k in range(n)]
                tau = [1.0 + 0.5 * k for k in range(n)]
                yield sel + ["--q", csv([0.0] * n), "--json"]
                yield sel + ["--q", csv(q), "--json"]
                yield sel + ["--q", csv(q), "--qd", csv(qd), "--qdd", csv(qdd), "--tau", csv(tau),
                             "--wrench", "1,-2,3,0.1,-0.2,0.3", "--json"]
                yield sel + ["--q", csv(q), "--qd", csv(qd), "--qdd", csv(qdd), "--backend",
                             "generated", "--json"]
                yield sel + ["--q", csv(q)]  # the readable form
                out = run(binary, sel + ["--q", csv(q), "--json"])
                if out["rc"] == 0:
                    x = json.loads(out["stdout"])["x"]
                    mx = len(x)
                    yield sel + ["--x", csv(x), "--json"]
                    yield sel + ["--x", csv(x), "--all-solutions", "--json"]
                    yield sel + ["--x", csv(x), "--xd", csv([0.01 * (k + 1) for k in range(mx)]),
                                 "--xdd", csv([-0.02 * (k + 1) for k in range(mx)]), "--json"]
                    yield sel + ["--x", csv(x), "--elbow", "negative", "--json"]
                    yield sel + ["--x", csv(x), "--seed", csv(q), "--json"]
                yield sel + ["--q", csv(q), "--xd", "0"]
            else:
                text = open(robot).read()
                homes = re.findall(r"home:\s*\[([^\]]*)\]", text)
                # The part's own home if the file has one per part in order, else zeros.
                home = None
                for h in homes:
                    v = [unit(t) for t in h.split(",")]
                    if len(v) == n:
                        home = v
                        break
                home = home or [0.0] * n
                near = [h + 0.01 * (k + 1) * (-1) ** k for k, h in enumerate(home)]
                xd = [0.05 - 0.01 * k for k in range(n)]
                xdd = [0.1 * (-1) ** k for k in range(n)]
                tau = [0.5 + 0.25 * k for k in range(n)]
                yield sel + ["--x", csv(home), "--json"]
                yield sel + ["--x", csv(near), "--xd", csv(xd), "--xdd", csv(xdd), "--json"]
                yield sel + ["--x", csv(near), "--xd", csv(xd), "--tau", csv(tau), "--json"]
                yield sel + ["--x", csv(near), "--xd", csv(xd), "--backend", "generated", "--json"]
                yield sel + ["--x", csv(near)]
                out = run(binary, sel + ["--x", csv(near), "--json"])
                if out["rc"] == 0:
                    q = json.loads(out["stdout"])["q"]
                    yield sel + ["--q", csv(q), "--json"]
                    yield sel + ["--q", csv(q), "--seed", csv(near), "--xd", csv(xd), "--json"]
                yield sel + ["--x", csv(near), "--qd", "0"]
                yield sel + ["--x", csv(near), "--all-solutions", "--json"]
        yield [robot, "--part", "nosuch", "--q", "0", "--json"]
    yield ["robots/agebot.yaml", "--part", "all", "--q", "0,0,0,0,0.1,0.1,0.1", "--json"]
    yield from whole_requests(binary)


def whole_requests(binary):
    """`--part all` on the two-part robots: by actuators, by task (with rates and forces), and
    the requests it refuses."""
    wrist = "0.1445921267793023,0.15169902474081073,0.14044034135595265"  # x = (0.05, 0.1, -0.1)
    for robot, q in [("robots/agebot.yaml", "0.1,0.2,-0.3,0.4," + wrist),
                     ("robots/agebot-2scara.yaml", "0.1,0.2,-0.3,0.4," + wrist),  # no assembly
                     # the five-bar's point at (0.15, 0.9) m: its stated working mode
                     ("robots/agebot-2scara.yaml",
                      "0.1,0.5963816003377561,1.8591631724106303,0.4," + wrist),
                     ("robots/five-bar.yaml", None)]:
        sel = [robot, "--part", "all"]
        yield sel + ["--json"]  # neither --x nor --q: the message lists both
        if q is None:
            # Its actuators' count from that message; each a little off zero.
            message = run(binary, sel + ["--json"])["stderr"]
            found = re.search(r"--q \((\d+) values", message)
            if not found:
                continue
            q = csv([0.05 * (k + 1) for k in range(int(found.group(1)))])
        yield sel + ["--q", q, "--json"]
        yield sel + ["--q", q]
        out = run(binary, sel + ["--q", q, "--json"])
        if out["rc"] != 0:
            continue
        x = json.loads(out["stdout"])["x"]
        n = len(x)
        xd = csv([0.02 * (k + 1) * (-1) ** k for k in range(n)])
        tau = csv([1.0 + 0.5 * k for k in range(n)])
        yield sel + ["--x", csv(x), "--json"]
        yield sel + ["--x", csv(x), "--xd", xd, "--json"]
        yield sel + ["--x", csv(x), "--xd", xd, "--tau", tau, "--json"]
        yield sel + ["--q", q, "--tau", tau, "--json"]
        yield sel + ["--x", csv(x), "--xd", xd]
        for bad in (["--q", q, "--qd", "0"], ["--xd", xd], ["--q", "0,1"], ["--x", "0"],
                    ["--q", q, "--backend", "generated"], ["--q", q, "--all-solutions"],
                    ["--q", q, "--tau", "1"], ["--x", csv(x), "--seed", "0"]):
            yield sel + bad + ["--json"]


def fnv1a64(data):
    """FNV-1a, 64 bits: the fingerprint `tests/eval_facade.rs` computes alike."""
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def main():
    binary, out_path = sys.argv[1], sys.argv[2]
    records = [run(binary, args) for args in requests(binary)]
    with open(out_path, "w") as f:
        json.dump(records, f, indent=1)
    if len(sys.argv) > 3:  # the fingerprints file of tests/eval_facade.rs
        with open(sys.argv[3], "w") as f:
            for r in records:
                data = r["stdout"].encode() + b"\0" + r["stderr"].encode()
                f.write(f"{fnv1a64(data):016x}\t{r['rc']}\t{json.dumps(r['args'])}\n")
    ok = sum(r["rc"] == 0 for r in records)
    print(f"{len(records)} requests, {ok} succeeded", file=sys.stderr)


if __name__ == "__main__":
    main()
