format: skilligent.scenario/1
name: the person moves the cup once the teabag is in
placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
time_limit: 60.0
unavailable_sensors: []
events:
  - {type: move_cup, trigger: {after: carrying_teabag, delay: 0.5}, to: [0.56, 0.05]}
