# An appendage modal-data file (docs/appendage-format.md) run as if it were
# a deck: the message says what the file is.
format: coning-appendage-1
name: stub
integrals:
  mass: 1
modes:
  - {sigma: 1}
