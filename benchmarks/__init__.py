"""Benchmarks: ``make bench`` (all) or ``python -m benchmarks NAME`` (one ``bench_NAME.py``).

Every benchmark prints the machine it ran on and ratios against a baseline run in the same process.
"""
