format: skilligent.scenario/1
name: a slow person moves the cup, reaching over from the robot's right (the teabag's side)
placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
time_limit: 60.0
unavailable_sensors: []
events:
  # approach: first 12 cm out from over the cup towards the teabag (-y) and up, then in; speed 0.7
  - {type: move_cup, trigger: {time: 1.0}, to: [0.56, 0.05], approach: [0, -1, 0.3], speed: 0.7}
