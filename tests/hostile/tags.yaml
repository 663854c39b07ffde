name: !!binary aGVsbG8=
serial: !!set {a, b}
parallel: !custom [1]
