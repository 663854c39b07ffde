name: r
serial:
	- name: arm
	  gravity: [0, 0, -9.81]
