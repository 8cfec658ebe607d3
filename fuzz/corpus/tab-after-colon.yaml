mixture:
  size_ratio:	1.5
  large_fraction:	0.5
