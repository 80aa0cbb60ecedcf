"""One module per figure of the report, named after the figure it makes: a table in, a
matplotlib Figure out (the report's writer saves it)."""
