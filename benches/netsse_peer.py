"""Times the open Python peer on the default `searisk assess` grid, for the comparison in the
closing note and docs/performance.md (it is not part of the test suite).

NetSSE (DTU, GPL-3.0) computes closed-form heave and pitch amplitudes (heaveCF, pitchCF). This
script imports `netsse/model/ship.py` from an unpacked wheel whose path is given as argv[1]
(NetSSE 2.2.0 declares Python >= 3.12; its ship module only needs numpy) and evaluates heave
and pitch on the same grid searisk's assess uses: SuperSeaCat 3, 4 speeds x 13 headings x 24
spreading directions, 801 frequencies, then the spectral moments m0 with the cos^2 weights.
It does less than searisk (no point motions, accelerations, relative motion, VBM, events, files
or plots), so the ratio understates searisk's advantage.

    python3 benches/netsse_peer.py /path/to/unpacked/wheel
"""
import importlib.util, sys, time, math
import numpy as np

spec = importlib.util.spec_from_file_location("nship", sys.argv[1] + "/netsse/model/ship.py")
nship = importlib.util.module_from_spec(spec)
spec.loader.exec_module(nship)

L, B0, T, CB = 88.0, 14.2, 2.6, 0.372
om = np.linspace(0.05, 4.0, 801)
speeds = [v * 1852 / 3600 for v in (5, 20, 30, 40)]
headings = np.arange(0, 181, 15)
mu = -90 + (np.arange(24) + 0.5) * 7.5
w = np.cos(np.radians(mu)) ** 2
w /= w.sum()
hs, tp, g = 2.5, 8.0, 3.3
wp = 2 * math.pi / tp
sig = np.where(om <= wp, 0.07, 0.09)
S = (1 - 0.287 * math.log(g)) * 5 / 16 * hs**2 * wp**4 * om**-5 * np.exp(-1.25 * (wp / om) ** 4) * g ** np.exp(-0.5 * ((om - wp) / (sig * wp)) ** 2)

def run():
    out = []
    for U in speeds:
        for nu in headings:
            m0h = m0p = 0.0
            for mj, wj in zip(mu, w):
                beta = nu - mj
                h = np.abs(nship.heaveCF(om, beta, U, L, B0, T, CB))
                p = np.abs(nship.pitchCF(om, beta, U, L, B0, T, CB))
                m0h += wj * np.trapezoid(h**2 * S, om)
                m0p += wj * np.trapezoid(p**2 * S, om)
            out.append((m0h, m0p))
    return out

run()
times = []
for _ in range(5):
    t0 = time.perf_counter(); run(); times.append(time.perf_counter() - t0)
print(f"netsse heave+pitch, assess grid: median {sorted(times)[2]*1e3:.1f} ms over 5 runs")
