format: skilligent.scenario/1
name: the cup set 8 cm beyond the farthest demonstrated position (still in reach)
placement: {teabag: [0.44, -0.26], cup: [0.66, 0.0], kettle: [0.46, 0.25], hand: [0.80, 0.0, 0.2]}
fixed: [cup, hand]   # the person stands back from the far cup
time_limit: 60.0
unavailable_sensors: []
events: []
