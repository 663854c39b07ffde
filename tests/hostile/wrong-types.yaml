name: [not, a, name]
serial: arm
parallel: {name: wrist}
