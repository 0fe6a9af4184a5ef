format: skilligent.scenario/1
name: nominal tea service, every reading two ticks (80 ms) late
placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
time_limit: 60.0
unavailable_sensors: []
sensors: {latency: 2}
events: []
