bodies:
  - name: a
    mass: 1
    mass: 2
