name: r
description: &d [x, x, x, x, x, x, x, x, x, x, x, x, x, x, x, x, x, x, x, x]
serial: [*d, *d, *d]
