name: bad_sweep
sweep:
  oracle.eror_rate: [0.1]
