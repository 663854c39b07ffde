? [complex, key]
: value
name: r
