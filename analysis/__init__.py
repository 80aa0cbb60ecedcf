"""bvhlab's analysis: Google Benchmark JSON results -> tables, figures and reports/report.md."""
