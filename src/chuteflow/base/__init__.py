"""The bottom layer: input checks, Brent root finding, parameter grids, the end of a process; imports no chuteflow."""
