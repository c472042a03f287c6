"""What a user would do with a results folder: the accelerance A/F from timeseries.csv with
numpy (rfft of the force and the acceleration, the same exponential window as the spectra,
exp(-t/tau) at each row's time), compared with accelerance.csv over (0, band].

    accelerance_from_timeseries.py FOLDER [TOLERANCE_dB]

The rfft's bins are those of accelerance.csv when the record's length T = 1/df (df its
frequency step) is a whole number P of row intervals: the rows are zero-padded to 2P, and
every second bin is taken. (The first row need not be at t = 0: a common delay of force and
acceleration cancels in A/F.) Prints the largest difference in dB and where; exits 1 when
it exceeds the tolerance (default 0.1 dB), 2 when the bins cannot be matched.
"""
import json
import os
import sys

import numpy as np


def main():
    folder = sys.argv[1]
    tolerance_dB = float(sys.argv[2]) if len(sys.argv) > 2 else 0.1
    rows = np.genfromtxt(os.path.join(folder, "timeseries.csv"), delimiter=",", names=True)
    reference = np.genfromtxt(os.path.join(folder, "accelerance.csv"), delimiter=",", names=True)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    band_Hz = summary["frequency_band_Hz"]
    tau = float(summary["scene"]["Output"]["Exponential window"])
    sensor = summary["sensors"][0]["name"]

    t = rows["time_s"]
    row_interval = np.median(np.diff(t))
    frequency = reference["frequency_Hz"]
    period = 1 / ((frequency[1] - frequency[0]) * row_interval)  # record length in rows
    P = int(round(period))
    if abs(period - P) > 1e-6 * P or 2 * P < len(t):
        print(f"the record ({period} rows) is not a whole number of rows: bins differ")
        return 2
    window = np.exp(-t / tau) if tau > 0 else np.ones_like(t)
    F = np.fft.rfft(rows["force_N"] * window, 2 * P)[::2]
    A = np.fft.rfft(rows[sensor + "_a_m_s2"] * window, 2 * P)[::2]
    k = (frequency > 0) & (frequency <= band_Hz)
    level = 20 * np.log10(np.abs(A[: len(frequency)] / F[: len(frequency)]))
    difference = level[k] - reference[sensor + "_dB"][k]
    worst = int(np.argmax(np.abs(difference)))
    print(f"accelerance from timeseries.csv against accelerance.csv over (0, {band_Hz:g}] Hz "
          f"(window {tau:g} s, {len(t)} rows from t = {t[0]:.6g} s): largest difference "
          f"{difference[worst]:+.3g} dB at {frequency[k][worst]:.1f} Hz "
          f"({level[k][worst]:.2f} dB against {reference[sensor + '_dB'][k][worst]:.2f} dB)")
    return 0 if np.max(np.abs(difference)) <= tolerance_dB else 1


if __name__ == "__main__":
    sys.exit(main())
