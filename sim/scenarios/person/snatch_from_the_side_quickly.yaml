format: skilligent.scenario/1
name: a quick person snatches the teabag, reaching in from the cup's side
placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
time_limit: 60.0
unavailable_sensors: []
events:
  # approach: the palm first goes 12 cm out from beside the carried teabag towards the cup (+y)
  # and a little up, keeping clear of the arm, then in; speed 1.5: every move in 2/3 of the time
  - {type: snatch_teabag, trigger: {while: carrying_teabag}, put: [0.42, -0.16], approach: [0, 1, 0.3], speed: 1.5}
