name: *nope
