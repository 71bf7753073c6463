"""Size a LOX/HTPB hybrid motor, fly the reference ascent and a hybrid
design, and plot them (with matplotlib, if it is installed).

    python python/examples/size_and_fly.py [OUT_DIR]

Prints the motor's summary and both flights' insertion states; with
matplotlib, writes motor.png and ascent.png into OUT_DIR (default: the
current directory).
"""

import sys
from pathlib import Path

import lvmdo

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")

# 1. The motor: the article's design 20245 with a longer burn.
design = lvmdo.HybridDesign(t_burn_s=40.0)
motor = lvmdo.size_motor(design)
print(f"{design}")
print(
    f"  Isp {motor['isp_s']:.1f} s, average thrust {motor['thrust_avg_n'] / 1e3:.1f} kN, "
    f"propellant {motor['propellant_mass_kg']:.0f} kg, stage {motor['stage_mass_kg']:.0f} kg, "
    f"It/w0 {motor['it_over_w0_s']:.1f} s"
)

# 2. The flights: the original all-solid Minotaur-I and the hybrid design.
analysis = lvmdo.CoupledAnalysis.minotaur_i()
flights = {}
for label, d in (("original (Orion 38)", None), ("hybrid, t_burn 40 s", design)):
    r = analysis.evaluate(d)
    print(
        f"{label}: {r['outcome']}, h {r['altitude_m'] / 1e3:.2f} km, V {r['velocity_m_s']:.2f} m/s, "
        f"gamma {r['flight_path_angle_deg']:.4f} deg, i {r['inclination_deg']:.3f} deg"
    )
    flights[label] = analysis.fly(d)

# 3. Plots, if matplotlib is there.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no plots")
    sys.exit(0)

fig, ax = plt.subplots(1, 2, figsize=(10, 4))
c = motor["curve"]
ax[0].plot(c["time_s"], c["thrust_vac_n"] / 1e3)
ax[0].set(xlabel="time since ignition, s", ylabel="vacuum thrust, kN", title="Hybrid motor")
b = motor["ballistics"]
ax[1].plot(b["t_s"], b["chamber_pressure_pa"] / 1e6)
ax[1].set(xlabel="time since ignition, s", ylabel="chamber pressure, MPa", title="Chamber pressure")
fig.tight_layout()
fig.savefig(out / "motor.png", dpi=120)

fig, ax = plt.subplots(1, 3, figsize=(14, 4))
for label, f in flights.items():
    ax[0].plot(f.t_s, f.altitude_m / 1e3, label=label)
    ax[1].plot(f.t_s, f.speed_m_s, label=label)
    ax[2].plot(f.t_s, f.flight_path_angle_deg, label=label)
ax[0].set(xlabel="t, s", ylabel="altitude, km")
ax[1].set(xlabel="t, s", ylabel="inertial speed, m/s")
ax[2].set(xlabel="t, s", ylabel="flight-path angle, deg")
ax[0].legend()
fig.tight_layout()
fig.savefig(out / "ascent.png", dpi=120)
print(f"wrote {out / 'motor.png'} and {out / 'ascent.png'}")
