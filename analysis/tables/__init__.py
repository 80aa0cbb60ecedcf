"""One module per table of the report, named after the table it makes: DataFrames in, a
tidy table and its Markdown out."""
