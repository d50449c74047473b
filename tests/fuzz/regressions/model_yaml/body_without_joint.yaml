name: x
bodies:
  - {name: b, mass: 1}
