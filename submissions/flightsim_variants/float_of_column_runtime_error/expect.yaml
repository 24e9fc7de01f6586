# float() of a (1, 1) product, which NumPy 2 refuses
verdict: runtime_error
message: 'only 0-dimensional arrays .*NumPy 2 no longer'
