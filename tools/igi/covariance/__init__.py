"""Covariance analysis and error budget of the navigation filter (docs/covariance.md).

The C executable igi-covariance propagates the augmented covariance of the truth error
state and the filter's estimate along a scenario and writes it, split by error source, in
the container format of covfile.py; this package reads it and computes the true RMS errors
beside the filter's 1-sigma, the error budget by group and by source, the top-contributor
tables, the sandpile figures, budget.json, and the cross-check against a Monte Carlo
campaign (tools/igi/campaign).
"""
