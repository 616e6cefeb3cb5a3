"""The studies of many runs: the paper's reproduction, the comparison of laws
and baselines, their figures and tables. Imports ``runs`` and below."""
