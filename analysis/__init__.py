"""bvhlab's analysis: Google Benchmark JSON results -> tables, figures and reports/report.md.

Data runs one way: load/ (results JSON -> DataFrames, checked against experiments/*.json and the
registries each run recorded) -> stats/ and claims/ (pure functions to intervals and verdicts)
-> tables/ and figures/ (one module per output) -> report/ (sections composed, then one writer).
"""
