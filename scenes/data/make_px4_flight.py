#!/usr/bin/env python3
"""Writes px4_flight.csv: a PX4-style log of a quadcopter flying one banked
circle, as vehicle_attitude and vehicle_local_position give it merged on
their timestamps: microseconds since boot, q[0..3] the FRD body -> NED
attitude (w first, Hamilton), x, y, z the NED position in metres.

The flight: 6 s at 50 Hz, a circle of radius 8 m about (0, 8) north-east,
clockwise seen from above (heading = 60 deg/s, yaw about down), climbing from
5 m to 8 m, banked into the turn by the coordinated-turn angle
atan(v^2 / (r g)) and pitched 8 deg nose down to hold the speed.
"""
import math

R, OMEGA, G = 8.0, 2 * math.pi / 6, 9.80665
BOOT = 183_240_112  # the first timestamp, as a log recorded after boot has


def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def about(axis, angle):
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), *(s * c for c in axis))


def main():
    bank = math.atan((R * OMEGA) ** 2 / (R * G))
    rows = ["timestamp,q[0],q[1],q[2],q[3],x,y,z"]
    for k in range(301):
        t = k * 0.02
        a = OMEGA * t
        x, y, z = R * math.sin(a), R * (1 - math.cos(a)), -5.0 - 0.5 * t
        # Aerospace yaw, pitch, roll: intrinsic ZYX about the body's down, right, forward.
        q = quat_mul(quat_mul(about((0, 0, 1), a), about((0, 1, 0), math.radians(-8))), about((1, 0, 0), bank))
        rows.append(f"{BOOT + 20_000 * k},{q[0]:.9f},{q[1]:.9f},{q[2]:.9f},{q[3]:.9f},{x:.4f},{y:.4f},{z:.4f}")
    with open(__file__.replace("make_px4_flight.py", "px4_flight.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
