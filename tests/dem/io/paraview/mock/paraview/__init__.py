# A stand-in for ParaView's Python package: see simple.py.
