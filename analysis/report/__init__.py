"""The report: its sections composed from the loaded results, and the one writer that saves
every table, figure and the report itself."""
