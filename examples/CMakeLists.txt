# Example programs and data generators; see examples/README.md.
