"""The bottom layer: input checks, Brent root finding and parameter grids; imports nothing else of chuteflow."""
