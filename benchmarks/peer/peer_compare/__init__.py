"""`aatsipp plan` against AA-SIPP-m: the parts of benchmarks/peer/compare_aasippm.py."""
