"""Small helpers every part of the analysis shares."""
