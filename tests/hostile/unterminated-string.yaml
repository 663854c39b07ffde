name: "unterminated
serial: []
