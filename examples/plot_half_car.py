"""
The half car: bounce and pitch
==============================

The default terrain half car on the paper's double bump, the rear wheel meeting each bump a
wheelbase later: the seat's acceleration and the body's pitch, passive against active
(docs/half-car.md).
"""

import matplotlib.pyplot as plt
import qvm_rs

runs = {s: qvm_rs.simulate(s, vehicle=qvm_rs.HalfCar()) for s in ("passive", "active")}
fig, (seat, pitch) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, layout="constrained")
for name, h in runs.items():
    seat.plot(h.t, h.seat_acceleration, label=name)
    pitch.plot(h.t, h.pitch * 1e3, label=name)
seat.set(ylabel="seat acceleration (m/s²)", title="the half car on the double bump")
pitch.set(xlabel="time (s)", ylabel="pitch (mrad)")
seat.legend()
