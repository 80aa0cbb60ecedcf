"""The homework's claims as hypotheses, each judged from the results' DataFrames."""
