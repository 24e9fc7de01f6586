"""Time one control tick of RotorPy's Multirotor.step, for bench_dynamics.py.

Runs inside bench/.rotorpy-venv (RotorPy and its dependencies, not quadgrader),
so the job arrives as JSON on standard input: {"vehicle": {...}, "batches": N,
"rotor_commands_rpm": [[w1, w2, w3, w4], ...]} (one command per 2 ms tick). Prints one JSON line:
{"us_per_tick": [mean of each batch, microseconds], "rotorpy": version,
 "final_pos_m": [...], "final_quat_wxyz": [...]} (the end state of a batch).

The vehicle is the Nano+ in RotorPy's units (rad/s instead of rpm): rotor 1 on
+b1, 2 on +b2, 3 on -b1, 4 on -b2, reaction moments +, -, +, - about b3, the
full inertia matrix, motor time constant 1/km, aerodynamics off (the reference
model has none), and RotorPy's own integrator (solve_ivp, RK45, its default).

Usage: python rotorpy_tick.py < job.json
"""
import json
import sys
import time
from importlib.metadata import version

import numpy as np
from rotorpy.vehicles.multirotor import Multirotor

RPM = 2.0 * np.pi / 60.0  # rad/s per rpm


def nanoplus_for_rotorpy(v: dict) -> dict:
    L, I = v["arm_length"], v["I"]
    return {
        "mass": v["mass"],
        "Ixx": I[0][0], "Iyy": I[1][1], "Izz": I[2][2],
        "Ixy": I[0][1], "Ixz": I[0][2], "Iyz": I[1][2],
        "num_rotors": 4,
        "rotor_radius": 0.03,
        "rotor_pos": {"r1": np.array([L, 0.0, 0.0]), "r2": np.array([0.0, L, 0.0]),
                      "r3": np.array([-L, 0.0, 0.0]), "r4": np.array([0.0, -L, 0.0])},
        "rotor_directions": np.array([1, -1, 1, -1]),
        "rI": np.zeros(3),
        "c_Dx": 0.0, "c_Dy": 0.0, "c_Dz": 0.0,
        # N/rpm^2 -> N/(rad/s)^2
        "k_eta": v["kF"] / RPM ** 2, "k_m": v["kM"] / RPM ** 2,
        "k_d": 0.0, "k_z": 0.0, "k_h": 0.0, "k_flap": 0.0,
        "tau_m": 1.0 / v["km"],
        "rotor_speed_min": v["rotor_speed_min"] * RPM,
        "rotor_speed_max": v["rotor_speed_max"] * RPM,
        "motor_noise_std": 0.0,
    }


def main() -> None:
    job = json.load(sys.stdin)
    v, batches = job["vehicle"], int(job["batches"])
    hover = v["hover_rotor_speed"] * RPM
    state0 = {"x": np.zeros(3), "v": np.zeros(3), "q": np.array([0.0, 0.0, 0.0, 1.0]),
              "w": np.zeros(3), "wind": np.zeros(3), "rotor_speeds": np.full(4, hover)}
    quad = Multirotor(nanoplus_for_rotorpy(v), initial_state=state0,
                      control_abstraction="cmd_motor_speeds", aero=False)
    commands = [{"cmd_motor_speeds": np.array(w) * RPM} for w in job["rotor_commands_rpm"]]
    ticks = len(commands)
    dt = v["tick_s"]
    per_batch = []
    for _ in range(batches):
        state = {k: a.copy() for k, a in state0.items()}
        t0 = time.perf_counter()
        for control in commands:
            state = quad.step(state, control, dt)
        per_batch.append((time.perf_counter() - t0) / ticks * 1e6)
    # The last batch's end state, so the caller can check it flew the same vehicle.
    x, q = state["x"], state["q"]
    print(json.dumps({"us_per_tick": per_batch, "rotorpy": version("rotorpy"),
                      "final_pos_m": [float(a) for a in x],
                      "final_quat_wxyz": [float(q[3]), float(q[0]), float(q[1]), float(q[2])]}))


if __name__ == "__main__":
    main()
