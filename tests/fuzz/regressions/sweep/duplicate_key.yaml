specs: [a.yaml]
repeat: 2
repeat: 3
