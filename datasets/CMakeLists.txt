# Dataset generators (chainsaw, primitives) are added here; see datasets/README.md.
