"""Results JSON -> DataFrames: reading and checking results files against the experiment files,
the registries each run recorded, and which machine's results a report is made from."""
