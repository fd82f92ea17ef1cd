%YAML:1.0
---
# The tracker's settings for the synthetic sequences and the benchmark: ViSP's cube example
# (sample step 4, range 7), every other key at its default.
sample_step: 4
range: 7
