---
name: a
serial: []
---
name: b
...
---
