"""Time one control tick of RotorPy's Multirotor.step, for bench_dynamics.py.

Runs inside bench/.rotorpy-venv (RotorPy and its dependencies, not quadgrader)
and talks over standard input and output, one JSON line each way, so that the
caller can time its own batches in between (side by side under the same load):
    in:  {"vehicle": {...}, "rotor_commands_rpm": [[w1, w2, w3, w4], ...]}
         (one command per 2 ms tick)                      out: {"ready": version}
    in:  "batch"     out: {"us_per_tick": mean over the batch, microseconds}
    in:  "end"       out: {"final_pos_m": [...], "final_quat_wxyz": [...]}
                          (where the last batch ended), and the helper exits.

The vehicle is the Nano+ in RotorPy's units (rad/s instead of rpm): rotor 1 on
+b1, 2 on +b2, 3 on -b1, 4 on -b2, reaction moments +, -, +, - about b3, the
full inertia matrix, motor time constant 1/km, aerodynamics off (the reference
model has none), and RotorPy's own integrator (solve_ivp, RK45, its default).

Usage: bench/.rotorpy-venv/bin/python bench/rotorpy_tick.py (driven by bench_dynamics.py)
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


def reply(obj) -> None:
    sys.stdout.write(json.dumps(obj) + "\n")
    sys.stdout.flush()


def main() -> None:
    job = json.loads(sys.stdin.readline())
    v = job["vehicle"]
    hover = v["hover_rotor_speed"] * RPM
    state0 = {"x": np.zeros(3), "v": np.zeros(3), "q": np.array([0.0, 0.0, 0.0, 1.0]),
              "w": np.zeros(3), "wind": np.zeros(3), "rotor_speeds": np.full(4, hover)}
    quad = Multirotor(nanoplus_for_rotorpy(v), initial_state=state0,
                      control_abstraction="cmd_motor_speeds", aero=False)
    commands = [{"cmd_motor_speeds": np.array(w) * RPM} for w in job["rotor_commands_rpm"]]
    dt = v["tick_s"]
    state = state0
    reply({"ready": version("rotorpy")})
    for line in sys.stdin:
        if line.strip() != "batch":
            break
        state = {k: a.copy() for k, a in state0.items()}
        t0 = time.perf_counter()
        for control in commands:
            state = quad.step(state, control, dt)
        reply({"us_per_tick": (time.perf_counter() - t0) / len(commands) * 1e6})
    x, q = state["x"], state["q"]
    reply({"final_pos_m": [float(a) for a in x],
           "final_quat_wxyz": [float(q[3]), float(q[0]), float(q[1]), float(q[2])]})


if __name__ == "__main__":
    main()
