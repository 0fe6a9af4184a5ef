format: skilligent.scenario/1
name: the person knocks the carried teabag onto the table 8 cm from the cup
placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
time_limit: 60.0
unavailable_sensors: []
events:
  - {type: knock_teabag, trigger: {while: carrying_teabag, delay: 0.6}, put: [0.53, -0.08], frame: cup}
