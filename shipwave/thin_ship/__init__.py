"""Thin-ship reference (linear theory) for the ship-wave cases: ``shipwave reference``.

* :mod:`.hulls` -- the source strength of a hull: Wigley closed form, surface elements of a hull file;
* :mod:`.michell` -- Michell's wave resistance and Havelock's far-field amplitude;
* :mod:`.kelvin` -- the free-wave (Kelvin) elevation, optionally band-limited like an SPH field;
* :mod:`.profile` -- the full linear elevation along the waterline (2-D FFT, Rayleigh damping);
* :mod:`.netcdf`, :mod:`.cli` -- the CF file and the command line.

Frame of every function: the scene frame (bow at x = 0, x downstream, y transverse, z up, still
water z = 0).  Method: Michell 1898, Havelock 1932/1934, Tuck 1989, Newman 1977 (the derivations in
the modules' docstrings); checks: docs/validation.md "Thin-ship reference".
"""
