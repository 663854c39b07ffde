name: r
serial: []
