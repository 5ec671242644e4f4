#!/usr/bin/env python3
"""The hazardous-capture rate of the encounter integral (no sampling error) against the direct
counts of the simulation, in conditions raised until at least 20 captures come in 10 h (issue 24,
item 2a; docs/dynamic-stability.md, "Rare events").

    python3 studies/dsa_capture_rate_validation.py [BIN]      # BIN default target/release/searisk

Prints a Markdown table: per condition the direct count with its exact 95 % interval, the
encounter integral, their ratio, and whether the integral lies inside the count's interval.
Nothing is fitted: the integral uses the same capture floor as the simulation's detector.
"""
import json
import subprocess
import sys
import time

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/searisk"

# (ship, speed kn, heading deg, Hs m, Tp s, spreading n or None, hours)
CASES = [
    ("ships/ssc3.toml", 30, 0, 4.0, 10.0, None, 10),
    ("ships/ssc3.toml", 25, 0, 5.0, 12.0, None, 10),
    ("ships/ssc3.toml", 38, 0, 4.0, 12.0, None, 10),
    ("ships/ssc3.toml", 30, 20, 4.0, 10.0, None, 10),
    ("ships/ssc3.toml", 30, 0, 4.0, 10.0, 2, 10),
    ("ships/ssc3.toml", 25, 0, 5.0, 12.0, 2, 10),
    ("ships/naval-vessel-51m.toml", 15.55, 0, 3.0, 7.0, None, 10),
    ("ships/naval-vessel-51m.toml", 12.0, 0, 4.0, 8.0, None, 10),
    ("ships/naval-vessel-51m.toml", 15.55, 20, 3.0, 7.0, None, 10),
    ("ships/naval-vessel-51m.toml", 15.55, 0, 3.0, 7.0, 2, 10),
]


def g(x):
    return f"{x:.3g}"


def main():
    print("| ship | speed, heading | H_s, T_p, spreading | hours | direct: count, /h [95 %] | encounter integral /h | integral/direct | inside | wall |")
    print("|---|---|---|---|---|---|---|---|---|")
    for ship, kn, hd, hs, tp, n, hours in CASES:
        cmd = [BIN, "dsa", "broaching", "--ship", ship, "--speed-kn", str(kn), "--heading-deg", str(hd),
               "--hs", str(hs), "--tp", str(tp), "--hours", str(hours), "--format", "json"]
        if n is not None:
            cmd += ["--spreading-n", str(n)]
        t0 = time.time()
        d = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        wall = time.time() - t0
        e = next(e for e in d["events"] if e["name"] == "surf_riding")
        rate = e["direct"]["rate_per_hour"]
        lo, hi = e["direct"]["ci95_per_hour"]
        ei = d["captures_per_hour_encounter_integral"]
        name = "SuperSeaCat 3" if "ssc3" in ship else "naval 51 m"
        inside = "yes" if lo <= ei <= hi else "NO"
        if e["count"] < 20:
            inside += " (count < 20)"
        ratio = g(ei / rate) if rate > 0 else "-"
        spread = "long-crested" if n is None else f"cos^{n}"
        print(f"| {name} | {kn} kn, {hd}° | {hs} m, {tp} s, {spread} | {d['simulated_hours']:.0f} "
              f"| {e['count']}, {g(rate)} [{g(lo)}, {g(hi)}] | {g(ei)} | {ratio} | {inside} | {wall:.0f} s |")


if __name__ == "__main__":
    main()
