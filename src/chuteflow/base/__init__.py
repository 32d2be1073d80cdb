"""The bottom layer: input checks, Brent root finding, parameter grids and the end of a process; imports nothing else of chuteflow."""
