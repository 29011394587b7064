"""The CSV files Shizuku writes (postProcessing/sample/*.csv, errors.csv, study.csv): one header
row, lines starting with '#' are comments. Numeric columns become float arrays, others strings."""
import csv

import numpy as np


def readCsv(path):
    """{column name: numpy array} of one CSV file, columns in file order."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if line.strip() and not line.startswith("#")))
    if not rows:
        raise ValueError(f"{path}: no header row")
    header, body = rows[0], rows[1:]
    out = {}
    for k, name in enumerate(header):
        column = [r[k] if k < len(r) else "" for r in body]
        try:
            out[name] = np.array([float(v) for v in column])
        except ValueError:
            out[name] = np.array(column)
    return out
