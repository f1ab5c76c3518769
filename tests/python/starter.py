"""The course project's Python starter (main.py), without the animation.

Used only to generate the reference values pasted into the C++ tests:
    /usr/bin/python3 tests/python/starter.py noise      # numpy-legacy stream
    /usr/bin/python3 tests/python/starter.py run        # closed-loop P run
It keeps the starter's operation order so its numbers are the starter's.
"""
import sys

import numpy as np

time_step = 0.5
sim_time = 120
x_init, y_init, theta_init = 1.5, 0.0, np.pi / 2
v_max, v_min, w_max, w_min = 1, 0, 1, -1


def lissajous(k):
    xref_start = 0
    yref_start = 0
    A = 2
    B = 2
    a = 2 * np.pi / 50
    b = 3 * a
    T = np.round(2 * np.pi / (a * time_step))
    k = k % T
    delta = np.pi / 2
    xref = xref_start + A * np.sin(a * k * time_step + delta)
    yref = yref_start + B * np.sin(b * k * time_step)
    v = [A * a * np.cos(a * k * time_step + delta), B * b * np.cos(b * k * time_step)]
    thetaref = np.arctan2(v[1], v[0])
    return [xref, yref, thetaref]


def simple_controller(cur_state, ref_state):
    k_v = 0.55
    k_w = 1.0
    v = k_v * np.sqrt((cur_state[0] - ref_state[0]) ** 2 + (cur_state[1] - ref_state[1]) ** 2)
    v = np.clip(v, v_min, v_max)
    angle_diff = ref_state[2] - cur_state[2]
    angle_diff = (angle_diff + np.pi) % (2 * np.pi) - np.pi
    w = k_w * angle_diff
    w = np.clip(w, w_min, w_max)
    return [v, w]


def car_next_state(time_step, cur_state, control, noise=True):
    theta = cur_state[2]
    rot_3d_z = np.array([[np.cos(theta), 0], [np.sin(theta), 0], [0, 1]])
    f = rot_3d_z @ control
    mu, sigma = 0, 0.04
    w_xy = np.random.normal(mu, sigma, 2)
    mu, sigma = 0, 0.004
    w_theta = np.random.normal(mu, sigma, 1)
    w = np.concatenate((w_xy, w_theta))
    if noise:
        return cur_state + time_step * f.flatten() + w
    return cur_state + time_step * f.flatten()


def run(seed):
    np.random.seed(seed)
    error = 0.0
    cur_state = np.array([x_init, y_init, theta_init])
    states = [cur_state]
    cur_iter = 0
    while cur_iter * time_step < sim_time:
        cur_ref = lissajous(cur_iter)
        control = simple_controller(cur_state, cur_ref)
        cur_state = car_next_state(time_step, cur_state, control, noise=True)
        states.append(cur_state)
        error = error + np.linalg.norm(cur_state - cur_ref)
        cur_iter = cur_iter + 1
    return np.array(states), error


if __name__ == "__main__":
    if sys.argv[1] == "noise":
        for seed in (0, 10, 4294967295):
            np.random.seed(seed)
            values = []
            for _ in range(4):
                values.extend(np.random.normal(0, 0.04, 2))
                values.extend(np.random.normal(0, 0.004, 1))
            print(seed, ", ".join(float(v).hex() for v in values))
    elif sys.argv[1] == "run":
        states, error = run(10)
        for k in (1, 2, 10, 100, 240):
            print(k, ", ".join(float(v).hex() for v in states[k]))
        print("error", repr(error))
    elif sys.argv[1] == "reference":
        for k in (0, 1, 7, 25, 99, 100, 123):
            print(k, ", ".join(float(v).hex() for v in lissajous(k)))
