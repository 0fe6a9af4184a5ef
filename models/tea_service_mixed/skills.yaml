format: skilligent.skills/1
skills:
  m00:
    primitive: m00
    frame: kettle
    offset: [-0.000575, 0.002184, 0.15541]
    orientation: [1.0, 0.000102, -5.7e-05, 2.5e-05]
    gripper_command: 0.08
    rest: [0.188908, -0.105659, 0.272083, -2.276648, 0.034394, 2.20001, 1.237266]
    duration: 1.04
    spread: 0.045957
    instances: 25
    spreads: {world: 0.059247, start: 0.059411, teabag: 0.082789, cup: 0.068621, kettle: 0.045957, hand: 0.080198}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m01:
    primitive: m01
    frame: kettle
    offset: [0.000338, -0.000414, 0.014056]
    orientation: [1.0, 6.8e-05, -0.000249, -7.1e-05]
    gripper_command: 0.08
    rest: [0.282855, 0.150285, 0.204304, -2.438301, -0.059677, 2.583321, 1.300727]
    duration: 1.3
    spread: 0.002585
    instances: 50
    spreads: {world: 0.035855, start: 0.049734, teabag: 0.150186, cup: 0.051302, kettle: 0.002585, hand: 0.041832}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m02:
    primitive: m02
    frame: start
    offset: [-5.0e-06, 9.3e-05, -0.001837]
    orientation: [1.0, 0.000189, -0.000255, -7.0e-05]
    gripper_command: 0.0
    rest: [0.301312, 0.154489, 0.188282, -2.438439, -0.059836, 2.588112, 1.298134]
    duration: 0.54
    spread: 0.000612
    instances: 50
    spreads: {world: 0.034856, start: 0.000612, teabag: 0.149486, cup: 0.050892, kettle: 0.001814, hand: 0.041365}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m03:
    primitive: m03
    frame: start
    offset: [0.001145, -0.002132, 0.126675]
    orientation: [1.0, 0.000214, -0.000119, -3.7e-05]
    gripper_command: 0.0
    rest: [0.268784, -0.095484, 0.221247, -2.340402, 0.029432, 2.249055, 1.243721]
    duration: 1.12
    spread: 0.011463
    instances: 50
    spreads: {world: 0.03595, start: 0.011463, teabag: 0.148758, cup: 0.05206, hand: 0.046463}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m04:
    primitive: m04
    frame: cup
    offset: [0.000186, 0.110867, 0.127703]
    orientation: [1.0, 0.000117, -9.0e-05, -5.9e-05]
    gripper_command: 0.0
    rest: [0.107375, 0.104931, 0.089376, -2.300894, -0.014457, 2.382579, 0.990793]
    duration: 1.1
    spread: 0.005312
    instances: 50
    spreads: {world: 0.047253, start: 0.051891, teabag: 0.131991, cup: 0.005312, hand: 0.074933}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m05:
    primitive: m05
    frame: start
    offset: [8.0e-05, -1.9e-05, -0.001257]
    orientation: [1.0, 9.3e-05, -1.7e-05, -0.000799]
    gripper_command: 0.0
    rest: [0.106438, 0.106959, 0.084983, -2.332637, -0.012324, 2.438647, 0.985305]
    duration: 0.46
    spread: 0.001517
    instances: 50
    spreads: {world: 0.040532, start: 0.001517, teabag: 0.119823, cup: 0.003569, hand: 0.059804}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m06:
    primitive: m06
    frame: start
    offset: [1.6e-05, -0.126581, 0.072209]
    orientation: [-0.78883, 9.0e-06, 3.0e-06, 0.614612]
    gripper_command: 0.0
    rest: [-0.360467, 0.339487, -0.109425, -2.049739, 1.093448, 1.48185, -0.126204]
    duration: 2.18
    spread: 0.00331
    instances: 50
    spreads: {world: 0.041414, start: 0.00331, teabag: 0.120139, cup: 0.005064, hand: 0.062078}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m07:
    primitive: m07
    frame: start
    offset: [-0.000825, 2.2e-05, 0.002234]
    orientation: [-0.789428, 9.9e-05, 0.000132, 0.613843]
    gripper_command: 0.0
    rest: [-0.414893, 0.331963, -0.038165, -2.053426, 1.076424, 1.484978, -0.110833]
    duration: 1.0
    spread: 0.00129
    instances: 50
    spreads: {world: 0.040795, start: 0.00129, teabag: 0.120984, cup: 0.00536, hand: 0.062364}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289,
      kettle_hand_distance: 0.005289}
  m08:
    primitive: m08
    frame: start
    offset: [-0.000117, 0.001809, 0.096991]
    orientation: [0.876177, -0.000168, -0.000375, -0.48199]
    gripper_command: 0.0
    rest: [-0.31861, 0.062405, -0.065412, -2.04387, 0.905951, 1.606899, 0.163395]
    duration: 0.68
    spread: 0.001923
    instances: 50
    spreads: {world: 0.035446, start: 0.001923, teabag: 0.118042, cup: 0.005838, hand: 0.065515}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m09:
    primitive: m09
    frame: cup
    offset: [-0.000107, 0.219528, 0.087303]
    orientation: [0.999995, 0.000115, -0.000179, -0.003035]
    gripper_command: 0.0
    rest: [0.262698, 0.270775, 0.128849, -2.228085, -0.049654, 2.496857, 1.213892]
    duration: 1.28
    spread: 0.001732
    instances: 50
    spreads: {world: 0.041105, start: 0.006059, teabag: 0.118103, cup: 0.001732, hand: 0.06038}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m10:
    primitive: m10
    frame: cup
    offset: [-5.8e-05, 0.219511, 0.085065]
    orientation: [1.0, 0.000113, -0.00018, -0.000261]
    gripper_command: 0.0
    rest: [0.258982, 0.265538, 0.126447, -2.242133, -0.054614, 2.504002, 1.22939]
    duration: 0.16
    spread: 0.000362
    instances: 25
    spreads: {world: 0.035866, start: 0.000723, teabag: 0.07872, cup: 0.000362, hand: 0.052627}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m11:
    primitive: m11
    frame: start
    offset: [1.0e-05, -9.5e-05, -0.005927]
    orientation: [1.0, 5.2e-05, -0.000173, -6.6e-05]
    gripper_command: 0.08
    rest: [0.273529, 0.283008, 0.111875, -2.226846, -0.053476, 2.502011, 1.217788]
    duration: 0.44
    spread: 0.002129
    instances: 50
    spreads: {world: 0.041109, start: 0.002129, teabag: 0.117965, cup: 0.002329, hand: 0.060148}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  m12:
    primitive: m12
    frame: cup
    offset: [-0.000162, 0.219362, 0.133968]
    orientation: [1.0, 5.6e-05, -0.000128, -6.9e-05]
    gripper_command: 0.08
    rest: [0.26546, 0.188607, 0.124773, -2.209673, -0.036011, 2.389424, 1.200606]
    duration: 0.42
    spread: 0.000879
    instances: 50
    spreads: {world: 0.040901, start: 0.002915, teabag: 0.118614, cup: 0.000879, kettle: 0.002763, hand: 0.060965}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m13:
    primitive: m13
    frame: teabag
    offset: [0.008729, 0.001556, 0.142202]
    orientation: [1.0, -0.000102, -0.000152, 3.8e-05]
    gripper_command: 0.08
    rest: [-0.118732, 0.240721, -0.095183, -2.251571, 0.025965, 2.445449, 0.545117]
    duration: 1.2
    spread: 0.046496
    instances: 50
    spreads: {world: 0.148158, start: 0.117712, teabag: 0.046496, cup: 0.118114, kettle: 0.116887, hand: 0.146471}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m14:
    primitive: m14
    frame: teabag
    offset: [-0.000355, -0.000642, 0.027704]
    orientation: [1.0, -9.4e-05, -0.000323, 8.1e-05]
    gripper_command: 0.08
    rest: [-0.43066, 0.482101, -0.089919, -2.258802, 0.105921, 2.73577, 0.164809]
    duration: 0.68
    spread: 0.002642
    instances: 25
    spreads: {world: 0.04505, start: 0.043599, teabag: 0.002642, cup: 0.078744, kettle: 0.077674, hand: 0.053123}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m15:
    primitive: m15
    frame: start
    offset: [3.1e-05, 9.4e-05, -0.013999]
    orientation: [1.0, -9.6e-05, -0.000334, 9.5e-05]
    gripper_command: 0.08
    rest: [-0.470379, 0.52768, -0.065452, -2.237598, 0.087858, 2.750014, 0.174242]
    duration: 0.4
    spread: 0.005201
    instances: 50
    spreads: {world: 0.027422, start: 0.005201, teabag: 0.0063, cup: 0.051157, kettle: 0.078507, hand: 0.057749}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m16:
    primitive: m16
    frame: teabag
    offset: [6.1e-05, -5.8e-05, 0.007411]
    orientation: [1.0, -9.1e-05, -0.000321, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.509512, 0.540927, -0.034947, -2.231104, 0.047747, 2.770592, 0.19642]
    duration: 0.7
    spread: 0.001966
    instances: 50
    spreads: {world: 0.02463, start: 0.005753, teabag: 0.001966, cup: 0.048827, kettle: 0.078246, hand: 0.055898}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m17:
    primitive: m17
    frame: start
    offset: [0.000869, 0.004926, 0.126473]
    orientation: [1.0, -0.000138, -0.000225, 0.00012]
    gripper_command: 0.0
    rest: [-0.453809, 0.238882, -0.082148, -2.27484, 0.032484, 2.504502, 0.217695]
    duration: 0.78
    spread: 0.012193
    instances: 50
    spreads: {world: 0.027158, start: 0.012193, cup: 0.051691, kettle: 0.078821, hand: 0.06009}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m18:
    primitive: m18
    frame: cup
    offset: [-0.001181, -0.002457, 0.110574]
    orientation: [1.0, -8.8e-05, -0.000149, 1.4e-05]
    gripper_command: 0.0
    rest: [-0.047879, 0.13897, 0.035152, -2.361759, -0.008521, 2.476505, 0.770671]
    duration: 0.72
    spread: 0.008213
    instances: 50
    spreads: {world: 0.038929, start: 0.054896, cup: 0.008213, kettle: 0.042205, hand: 0.067028}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m19:
    primitive: m19
    frame: start
    offset: [0.000287, 0.001235, -0.029337]
    orientation: [1.0, -0.000106, -0.000171, 2.4e-05]
    gripper_command: 0.0
    rest: [-0.02804, 0.186697, 0.014118, -2.365086, -0.004342, 2.547252, 0.771077]
    duration: 0.48
    spread: 0.00417
    instances: 50
    spreads: {world: 0.039852, start: 0.00417, cup: 0.006073, kettle: 0.036653, hand: 0.061189}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m20:
    primitive: m20
    frame: start
    offset: [3.0e-05, -1.9e-05, 0.000957]
    orientation: [1.0, -2.0e-06, -0.00017, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.021332, 0.184262, 0.004007, -2.364838, -0.001025, 2.544786, 0.769206]
    duration: 0.44
    spread: 0.000228
    instances: 50
    spreads: {world: 0.039714, start: 0.000228, cup: 0.006291, kettle: 0.036872, hand: 0.061246}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m21:
    primitive: m21
    frame: cup
    offset: [-0.002659, 0.006551, 0.12116]
    orientation: [1.0, -1.5e-05, -0.00013, -5.0e-06]
    gripper_command: 0.08
    rest: [0.006593, 0.144984, 0.013919, -2.314966, -0.001814, 2.438313, 0.807471]
    duration: 1.08
    spread: 0.031849
    instances: 50
    spreads: {world: 0.048539, start: 0.031967, teabag: 0.048589, cup: 0.031849, kettle: 0.051586, hand: 0.072653}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m22:
    primitive: m22
    frame: cup
    offset: [0.000225, -1.8e-05, 0.001657]
    orientation: [1.0, -1.0e-06, -0.000222, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.013653, 0.383734, -0.00435, -2.351788, 0.004056, 2.738053, 0.764331]
    duration: 1.02
    spread: 0.000617
    instances: 50
    spreads: {world: 0.046475, start: 0.045627, teabag: 0.004559, cup: 0.000617, kettle: 0.002839, hand: 0.062596}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m23:
    primitive: m23
    frame: cup
    offset: [0.000234, -2.2e-05, 0.001389]
    orientation: [1.0, -1.0e-06, -0.000223, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.014451, 0.384177, -0.003231, -2.348506, 0.003103, 2.741669, 0.765327]
    duration: 0.6
    spread: 0.000299
    instances: 50
    spreads: {world: 0.046329, start: 0.000598, teabag: 0.004103, cup: 0.000299, kettle: 0.002332, hand: 0.059407}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, cup_kettle_distance: 0.005289,
      cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m24:
    primitive: m24
    frame: start
    offset: [3.0e-05, 8.0e-06, -8.6e-05]
    orientation: [1.0, 1.8e-05, -0.000177, 9.0e-06]
    gripper_command: 0.0
    rest: [-0.014793, 0.387585, -0.002799, -2.352054, 0.002648, 2.739115, 0.765602]
    duration: 0.48
    spread: 0.00029
    instances: 50
    spreads: {world: 0.045654, start: 0.00029, kettle: 0.002404, hand: 0.059406}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m25:
    primitive: m25
    frame: start
    offset: [3.3e-05, 2.5e-05, 0.001713]
    orientation: [1.0, 4.0e-06, -0.000204, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.014756, 0.38323, -0.002753, -2.35335, 0.00259, 2.738704, 0.765815]
    duration: 0.24
    spread: 0.001746
    instances: 50
    spreads: {world: 0.045555, start: 0.001746, kettle: 0.003287, hand: 0.059506}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m26:
    primitive: m26
    frame: hand
    offset: [-0.005251, -0.00022, 0.126091]
    orientation: [1.0, -1.2e-05, 0.000411, -2.0e-06]
    gripper_command: 0.0
    rest: [0.028243, 0.539779, 0.00807, -1.282519, -0.004477, 1.836101, 0.82131]
    duration: 1.38
    spread: 0.001445
    instances: 50
    spreads: {world: 0.047608, start: 0.058707, kettle: 0.059699, hand: 0.001445}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  m27:
    primitive: m27
    frame: hand
    offset: [-0.002935, -0.000269, 0.067802]
    orientation: [1.0, -1.5e-05, 0.000281, -7.0e-06]
    gripper_command: 0.0
    rest: [0.028962, 0.583071, 0.006608, -1.379379, -0.003751, 1.959015, 0.82095]
    duration: 0.76
    spread: 0.000692
    instances: 50
    spreads: {world: 0.048557, start: 0.001145, kettle: 0.065513, hand: 0.000692}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  m28:
    primitive: m28
    frame: start
    offset: [-0.002763, -0.000229, -0.000174]
    orientation: [1.0, -1.5e-05, 0.000286, -3.0e-06]
    gripper_command: 0.08
    rest: [0.028946, 0.573399, 0.006367, -1.395512, -0.003578, 1.946496, 0.820594]
    duration: 0.48
    spread: 0.000496
    instances: 50
    spreads: {world: 0.048067, start: 0.000496, kettle: 0.064665, hand: 0.00121}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  m29:
    primitive: m29
    frame: start
    offset: [-0.000396, -2.2e-05, 0.039536]
    orientation: [1.0, -1.8e-05, 0.000352, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028589, 0.542935, 0.006336, -1.325936, -0.003371, 1.859094, 0.82055]
    duration: 0.68
    spread: 0.000556
    instances: 50
    spreads: {world: 0.048249, start: 0.000556, teabag: 0.004262, cup: 0.00102, kettle: 0.064778, hand: 0.001266}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m30:
    primitive: m30
    frame: teabag
    offset: [0.001568, -0.000629, 0.027799]
    orientation: [1.0, -9.7e-05, -0.000318, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.437276, 0.500354, -0.109613, -2.224181, 0.124364, 2.718502, 0.130091]
    duration: 1.72
    spread: 0.00231
    instances: 25
    spreads: {world: 0.026674, start: 0.026718, teabag: 0.00231, cup: 0.043254, kettle: 0.035422, hand: 0.064649}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m31:
    primitive: m31
    frame: kettle
    offset: [0.001403, -0.002829, 0.135381]
    orientation: [1.0, 0.000142, -0.000122, -4.8e-05]
    gripper_command: 0.08
    rest: [0.240076, -0.056542, 0.249189, -2.345691, 0.017332, 2.248499, 1.272806]
    duration: 0.92
    spread: 0.046576
    instances: 25
    spreads: {world: 0.062231, start: 0.051926, teabag: 0.071431, cup: 0.059477, kettle: 0.046576, hand: 0.072761}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m32:
    primitive: m32
    frame: start
    offset: [5.7e-05, -7.0e-06, 0.000954]
    orientation: [1.0, 2.0e-06, -0.000172, 9.0e-06]
    gripper_command: 0.0
    rest: [-0.012797, 0.448383, -0.0023, -2.233917, 0.002212, 2.736613, 0.768623]
    duration: 0.12
    spread: 0.000884
    instances: 25
    spreads: {world: 0.047809, start: 0.000884, kettle: 0.002811, hand: 0.065545}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  m33:
    primitive: m33
    frame: start
    offset: [-4.3e-05, -3.0e-05, 0.009696]
    orientation: [1.0, 0.0, -0.000192, 8.0e-06]
    gripper_command: 0.0
    rest: [-0.01288, 0.434308, -0.002263, -2.234007, 0.001946, 2.678318, 0.768753]
    duration: 0.28
    spread: 0.003497
    instances: 25
    spreads: {world: 0.043419, start: 0.003497, kettle: 0.007025, hand: 0.064371}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  m34:
    primitive: m34
    frame: start
    offset: [-3.0e-06, 1.0e-06, -3.2e-05]
    orientation: [1.0, -1.0e-05, 0.000284, -1.4e-05]
    gripper_command: 0.0
    rest: [0.029633, 0.59902, 0.007329, -1.382359, -0.003836, 1.961662, 0.821397]
    duration: 0.12
    spread: 0.000125
    instances: 25
    spreads: {world: 0.049078, start: 0.000125, kettle: 0.065338, hand: 0.000898}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff00/m01:
    primitive: m01
    frame: kettle
    offset: [0.000861, -1.5e-05, 0.014176]
    orientation: [1.0, 7.2e-05, -0.000249, -7.1e-05]
    gripper_command: 0.08
    rest: [0.283701, 0.145639, 0.199217, -2.442263, -0.055456, 2.582376, 1.305949]
    duration: 1.44
    spread: 0.002301
    instances: 11
    spreads: {world: 0.028193, start: 0.044716, teabag: 0.104943, cup: 0.040412, kettle: 0.002301, hand: 0.029532}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff00/m14:
    primitive: m14
    frame: teabag
    offset: [6.0e-05, -0.000879, 0.027653]
    orientation: [1.0, -7.0e-05, -0.000282, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.330255, 0.479506, -0.070578, -2.264381, 0.082379, 2.741341, 0.322574]
    duration: 0.7
    spread: 0.001753
    instances: 4
    spreads: {world: 0.010594, start: 0.027645, teabag: 0.001753, cup: 0.009629, kettle: 0.010806, hand: 0.024657}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff00/m22:
    primitive: m22
    frame: cup
    offset: [0.00026, 3.4e-05, 0.001731]
    orientation: [1.0, -4.0e-06, -0.000231, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.028449, 0.366117, -0.010336, -2.38822, 0.009704, 2.751137, 0.737704]
    duration: 1.06
    spread: 0.000542
    instances: 16
    spreads: {world: 0.01627, start: 0.042591, teabag: 0.004528, cup: 0.000542, kettle: 0.002115, hand: 0.050497}
    keeps: {teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289, cup_kettle_distance: 0.005289,
      cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff02/m02:
    primitive: m02
    frame: start
    offset: [-1.1e-05, 5.5e-05, -0.001477]
    orientation: [1.0, 0.000165, -0.000256, -7.1e-05]
    gripper_command: 0.0
    rest: [0.298789, 0.154489, 0.196083, -2.438439, -0.061902, 2.588112, 1.298214]
    duration: 0.52
    spread: 0.000456
    instances: 24
    spreads: {world: 0.036622, start: 0.000456, teabag: 0.149208, cup: 0.067275, hand: 0.038806}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff03/m03:
    primitive: m03
    frame: start
    offset: [0.001745, -0.002292, 0.118099]
    orientation: [1.0, 0.000214, -0.000137, -9.0e-06]
    gripper_command: 0.0
    rest: [0.222964, -0.158945, 0.220187, -2.438627, 0.046144, 2.284169, 1.196204]
    duration: 1.08
    spread: 0.004906
    instances: 7
    spreads: {world: 0.011915, start: 0.004906, teabag: 0.076788, cup: 0.014308, hand: 0.012903}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff04/m04:
    primitive: m04
    frame: cup
    offset: [-5.7e-05, 0.110338, 0.127558]
    orientation: [1.0, 0.000117, -9.1e-05, -5.6e-05]
    gripper_command: 0.0
    rest: [0.104873, 0.108636, 0.087195, -2.313062, -0.012441, 2.391213, 0.98598]
    duration: 1.14
    spread: 0.004834
    instances: 46
    spreads: {world: 0.044708, start: 0.045166, teabag: 0.084993, cup: 0.004834, hand: 0.069534}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff04/m05:
    primitive: m05
    frame: cup
    offset: [-0.001571, 0.109322, 0.12634]
    orientation: [1.0, 8.7e-05, -2.3e-05, -0.000467]
    gripper_command: 0.0
    rest: [0.141858, 0.074432, 0.109041, -2.377553, -0.012063, 2.451022, 1.044244]
    duration: 1.14
    spread: 0.002197
    instances: 8
    spreads: {world: 0.005017, start: 0.044703, teabag: 0.004722, cup: 0.002197, hand: 0.005381}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff04/m09:
    primitive: m09
    frame: cup
    offset: [-2.7e-05, 0.219612, 0.085356]
    orientation: [1.0, 0.000112, -0.000169, -0.00049]
    gripper_command: 0.0
    rest: [0.235956, 0.246861, 0.132471, -2.269169, -0.049279, 2.511617, 1.188918]
    duration: 1.4
    spread: 0.000462
    instances: 8
    spreads: {world: 0.012782, start: 0.009694, teabag: 0.006873, cup: 0.000462, hand: 0.032996}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff05/m04:
    primitive: m04
    frame: start
    offset: [-0.000867, -0.003791, -0.000388]
    orientation: [1.0, 0.000144, -7.1e-05, -7.3e-05]
    gripper_command: 0.0
    rest: [0.275599, 0.093147, 0.158469, -2.110417, -0.0178, 2.200769, 1.229016]
    duration: 0.04
    spread: 0.001264
    instances: 4
    spreads: {world: 0.005993, start: 0.001264, teabag: 0.005994, cup: 0.005993, kettle: 0.001757, hand: 0.005993}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m05:
    primitive: m05
    frame: start
    offset: [5.7e-05, 5.4e-05, -0.000665]
    orientation: [1.0, 0.000117, -1.7e-05, -0.000909]
    gripper_command: 0.0
    rest: [0.10508, 0.102024, 0.087034, -2.338896, -0.012263, 2.442336, 0.985259]
    duration: 0.32
    spread: 0.000645
    instances: 32
    spreads: {world: 0.022024, start: 0.000645, teabag: 0.073409, cup: 0.003755, hand: 0.066363}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m10:
    primitive: m10
    frame: cup
    offset: [-5.6e-05, 0.219523, 0.085116]
    orientation: [1.0, 0.000116, -0.000177, -0.000268]
    gripper_command: 0.0
    rest: [0.255327, 0.265141, 0.122119, -2.241146, -0.053193, 2.503597, 1.218075]
    duration: 0.16
    spread: 0.000267
    instances: 22
    spreads: {world: 0.036912, start: 0.000518, teabag: 0.06406, cup: 0.000267, hand: 0.064024}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m15:
    primitive: m15
    frame: start
    offset: [-1.0e-06, 0.00038, -0.001168]
    orientation: [1.0, -9.8e-05, -0.000281, 9.2e-05]
    gripper_command: 0.08
    rest: [-0.463606, 0.501641, -0.061868, -2.230044, 0.072967, 2.728451, 0.176676]
    duration: 0.44
    spread: 0.001635
    instances: 13
    spreads: {world: 0.040208, start: 0.001635, teabag: 0.003234, cup: 0.028439, kettle: 0.089954, hand: 0.08795}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m19:
    primitive: m19
    frame: start
    offset: [1.0e-06, 4.1e-05, 0.0]
    orientation: [1.0, -9.2e-05, -0.000172, 1.7e-05]
    gripper_command: 0.0
    rest: [-0.029502, 0.135379, -0.004018, -2.41818, 0.000913, 2.552343, 0.744125]
    duration: 0.56
    spread: 2.2e-05
    instances: 7
    spreads: {world: 0.010111, start: 2.2e-05, cup: 0.007531, kettle: 0.016323, hand: 0.060017}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_kettle_distance: 0.005289,
      cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m23:
    primitive: m23
    frame: cup
    offset: [0.000249, -2.6e-05, 0.001389]
    orientation: [1.0, -1.0e-06, -0.000229, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.016116, 0.383488, -0.003436, -2.358889, 0.0032, 2.741959, 0.762249]
    duration: 0.6
    spread: 0.000254
    instances: 42
    spreads: {world: 0.035778, start: 0.000459, teabag: 0.003908, cup: 0.000254, kettle: 0.002437, hand: 0.05358}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m24:
    primitive: m24
    frame: cup
    offset: [0.000364, 0.000422, 0.001343]
    orientation: [1.0, -7.0e-06, -0.000192, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.023668, 0.384892, -0.006039, -2.30712, 0.005685, 2.720603, 0.750379]
    duration: 0.14
    spread: 0.000587
    instances: 6
    spreads: {world: 0.034777, start: 0.000724, teabag: 0.02592, cup: 0.000587, kettle: 0.003518, hand: 0.038235}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m25:
    primitive: m25
    frame: start
    offset: [2.0e-06, -3.7e-05, 7.0e-06]
    orientation: [1.0, 1.2e-05, -0.000161, 1.0e-06]
    gripper_command: 0.0
    rest: [0.003096, 0.42211, -0.000812, -2.284709, 0.000543, 2.742075, 0.786076]
    duration: 0.04
    spread: 0.000298
    instances: 18
    spreads: {world: 0.052293, start: 0.000298, kettle: 0.003197, hand: 0.067091}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m27:
    primitive: m27
    frame: start
    offset: [0.0, 1.6e-05, 1.0e-06]
    orientation: [1.0, -3.0e-06, 0.000258, -1.1e-05]
    gripper_command: 0.0
    rest: [0.027921, 0.510153, 0.007412, -1.418879, -0.003882, 1.929566, 0.821446]
    duration: 0.8
    spread: 0.000116
    instances: 3
    spreads: {world: 0.00065, start: 0.000116, kettle: 0.000824, hand: 0.00065}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289,
      kettle_hand_distance: 0.005289}
  aff05/m32:
    primitive: m32
    frame: start
    offset: [1.8e-05, -2.1e-05, 0.000193]
    orientation: [1.0, 1.2e-05, -0.000123, -3.0e-06]
    gripper_command: 0.0
    rest: [0.039173, 0.451358, 0.004404, -2.233243, -0.004239, 2.685082, 0.832473]
    duration: 0.08
    spread: 0.000385
    instances: 16
    spreads: {world: 0.046361, start: 0.000385, kettle: 0.002818, hand: 0.065363}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m33:
    primitive: m33
    frame: start
    offset: [-5.9e-05, 1.0e-05, 0.009931]
    orientation: [1.0, -5.0e-06, -0.000223, 9.0e-06]
    gripper_command: 0.0
    rest: [-0.032466, 0.353027, -0.006546, -2.362861, 0.005353, 2.71543, 0.740638]
    duration: 0.28
    spread: 0.002816
    instances: 14
    spreads: {world: 0.053303, start: 0.002816, kettle: 0.00479, hand: 0.060082}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff05/m34:
    primitive: m34
    frame: start
    offset: [-2.0e-06, 1.0e-06, -2.6e-05]
    orientation: [1.0, -1.0e-05, 0.000278, -1.6e-05]
    gripper_command: 0.0
    rest: [0.029661, 0.599528, 0.007429, -1.382999, -0.003878, 1.961469, 0.821731]
    duration: 0.12
    spread: 0.000103
    instances: 24
    spreads: {world: 0.054676, start: 0.000103, kettle: 0.064191, hand: 0.00088}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff06/m06:
    primitive: m06
    frame: start
    offset: [-1.1e-05, -0.127931, 0.072078]
    orientation: [-0.784882, -1.5e-05, 7.0e-06, 0.619645]
    gripper_command: 0.0
    rest: [-0.275534, 0.281789, -0.157547, -2.154889, 1.105248, 1.46584, -0.154044]
    duration: 2.22
    spread: 0.002678
    instances: 14
    spreads: {world: 0.020576, start: 0.002678, teabag: 0.031633, cup: 0.004847, hand: 0.032784}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff07/m07:
    primitive: m07
    frame: start
    offset: [-0.000824, 4.0e-06, 0.002045]
    orientation: [-0.788081, 9.9e-05, 0.000131, 0.615571]
    gripper_command: 0.0
    rest: [-0.413151, 0.324615, -0.041443, -2.054697, 1.087533, 1.4904, -0.119654]
    duration: 1.0
    spread: 0.001122
    instances: 43
    spreads: {world: 0.037256, start: 0.001122, teabag: 0.170418, cup: 0.004963, hand: 0.051071}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff08/m08:
    primitive: m08
    frame: start
    offset: [-0.000117, 0.001809, 0.096991]
    orientation: [0.876177, -0.000168, -0.000375, -0.48199]
    gripper_command: 0.0
    rest: [-0.31861, 0.062405, -0.065412, -2.04387, 0.905951, 1.606899, 0.163395]
    duration: 0.68
    spread: 0.001923
    instances: 50
    spreads: {world: 0.035446, start: 0.001923, teabag: 0.118042, cup: 0.005838, hand: 0.065515}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff09/m09:
    primitive: m09
    frame: cup
    offset: [8.0e-06, 0.219509, 0.087937]
    orientation: [0.999993, 0.000129, -0.000192, -0.003757]
    gripper_command: 0.0
    rest: [0.264744, 0.256085, 0.157382, -2.256854, -0.053974, 2.50661, 1.253317]
    duration: 1.26
    spread: 0.000857
    instances: 16
    spreads: {world: 0.014943, start: 0.005508, teabag: 0.043945, cup: 0.000857, hand: 0.030461}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff10/m10:
    primitive: m10
    frame: start
    offset: [-0.000118, -9.8e-05, -0.008476]
    orientation: [1.0, 6.1e-05, -0.0002, -7.2e-05]
    gripper_command: 0.08
    rest: [0.303215, 0.273201, 0.14919, -2.258487, -0.069327, 2.527829, 1.288964]
    duration: 0.36
    spread: 0.000309
    instances: 3
    spreads: {world: 0.00032, start: 0.000309, teabag: 0.000413, cup: 0.000362, hand: 0.000353}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff10/m11:
    primitive: m11
    frame: start
    offset: [-1.3e-05, -0.000176, -0.006673]
    orientation: [1.0, 5.1e-05, -0.000174, -6.5e-05]
    gripper_command: 0.08
    rest: [0.265391, 0.289846, 0.108915, -2.213896, -0.054567, 2.503479, 1.21083]
    duration: 0.44
    spread: 0.001409
    instances: 39
    spreads: {world: 0.047058, start: 0.001409, teabag: 0.185042, cup: 0.001717, hand: 0.066862}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff11/m12:
    primitive: m12
    frame: cup
    offset: [-9.7e-05, 0.219336, 0.133942]
    orientation: [1.0, 4.9e-05, -0.000129, -6.1e-05]
    gripper_command: 0.08
    rest: [0.24459, 0.170961, 0.130499, -2.224037, -0.031515, 2.39734, 1.181045]
    duration: 0.44
    spread: 0.001353
    instances: 17
    spreads: {world: 0.012794, start: 0.003234, teabag: 0.05132, cup: 0.001353, kettle: 0.004353, hand: 0.037068}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff11/m21:
    primitive: m21
    frame: teabag
    offset: [0.021949, 0.000932, 0.188017]
    orientation: [1.0, -1.7e-05, -0.000119, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.006973, 0.189867, -0.001818, -2.2801, 0.000103, 2.365702, 0.77716]
    duration: 1.2
    spread: 0.027497
    instances: 5
    spreads: {world: 0.043096, start: 0.027972, teabag: 0.027497, cup: 0.032524, kettle: 0.031641, hand: 0.058962}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff12/m13:
    primitive: m13
    frame: kettle
    offset: [-0.001447, -0.221608, 0.048566]
    orientation: [1.0, -7.2e-05, -0.00012, 3.0e-06]
    gripper_command: 0.08
    rest: [0.019415, 0.197215, -0.006129, -2.273502, 0.001504, 2.436529, 0.798027]
    duration: 1.2
    spread: 0.045824
    instances: 24
    spreads: {world: 0.077299, start: 0.046451, teabag: 0.054464, cup: 0.045847, kettle: 0.045824, hand: 0.093867}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff13/m13:
    primitive: m13
    frame: teabag
    offset: [0.014241, 0.015899, 0.146252]
    orientation: [1.0, -0.000191, -0.000182, 9.0e-05]
    gripper_command: 0.08
    rest: [-0.308361, 0.243582, -0.215773, -2.234756, 0.082803, 2.452306, 0.20419]
    duration: 1.18
    spread: 0.032525
    instances: 14
    spreads: {world: 0.0443, start: 0.041863, teabag: 0.032525, cup: 0.041721, kettle: 0.040219, hand: 0.05464}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff13/m14:
    primitive: m14
    frame: teabag
    offset: [0.000483, 0.000123, 0.027751]
    orientation: [1.0, -9.6e-05, -0.000313, 8.3e-05]
    gripper_command: 0.08
    rest: [-0.442724, 0.488446, -0.095172, -2.251427, 0.10979, 2.734269, 0.157668]
    duration: 0.68
    spread: 0.00283
    instances: 9
    spreads: {world: 0.026044, start: 0.038387, teabag: 0.00283, cup: 0.029463, kettle: 0.03069, hand: 0.040459}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff13/m30:
    primitive: m30
    frame: teabag
    offset: [0.001179, 0.000319, 0.027334]
    orientation: [1.0, -0.000103, -0.000356, 7.7e-05]
    gripper_command: 0.08
    rest: [-0.463943, 0.481852, -0.112066, -2.265635, 0.132081, 2.741263, 0.097084]
    duration: 1.84
    spread: 0.003413
    instances: 3
    spreads: {world: 0.003416, start: 0.003636, teabag: 0.003413, cup: 0.003416, kettle: 0.003416, hand: 0.003416}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff15/m17:
    primitive: m17
    frame: start
    offset: [0.000744, 0.00315, 0.136624]
    orientation: [1.0, -9.9e-05, -0.000212, 0.000114]
    gripper_command: 0.0
    rest: [-0.455932, 0.232511, -0.088846, -2.294486, 0.029773, 2.491163, 0.219042]
    duration: 0.8
    spread: 0.004689
    instances: 6
    spreads: {world: 0.029082, start: 0.004689, cup: 0.051862, kettle: 0.095864, hand: 0.067464}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff15/m27:
    primitive: m27
    frame: hand
    offset: [-0.002731, -0.000182, 0.068088]
    orientation: [1.0, -1.9e-05, 0.000253, -2.0e-06]
    gripper_command: 0.0
    rest: [0.027006, 0.509892, 0.008784, -1.420497, -0.004593, 1.930876, 0.82149]
    duration: 0.64
    spread: 0.000235
    instances: 3
    spreads: {world: 0.000303, start: 0.000421, kettle: 0.006556, hand: 0.000235}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff16/m18:
    primitive: m18
    frame: cup
    offset: [-0.001168, -0.002006, 0.110346]
    orientation: [1.0, -8.7e-05, -0.000144, 1.7e-05]
    gripper_command: 0.0
    rest: [-0.045988, 0.170069, 0.041215, -2.347736, -0.009566, 2.470395, 0.775243]
    duration: 0.72
    spread: 0.008075
    instances: 39
    spreads: {world: 0.043168, start: 0.043684, cup: 0.008075, kettle: 0.04099, hand: 0.062408}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff17/m20:
    primitive: m20
    frame: start
    offset: [3.0e-05, -1.9e-05, 0.000957]
    orientation: [1.0, -2.0e-06, -0.00017, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.021332, 0.184262, 0.004007, -2.364838, -0.001025, 2.544786, 0.769206]
    duration: 0.44
    spread: 0.000228
    instances: 50
    spreads: {world: 0.039714, start: 0.000228, cup: 0.006291, kettle: 0.036872, hand: 0.061246}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff18/m13:
    primitive: m13
    frame: teabag
    offset: [0.011692, 0.003394, 0.126786]
    orientation: [1.0, -0.000103, -0.000174, 7.0e-05]
    gripper_command: 0.08
    rest: [-0.260604, 0.242291, -0.154038, -2.303776, 0.069526, 2.516327, 0.319678]
    duration: 1.42
    spread: 0.038174
    instances: 8
    spreads: {world: 0.051584, start: 0.050716, teabag: 0.038174, cup: 0.051576, kettle: 0.051835, hand: 0.072077}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff18/m14:
    primitive: m14
    frame: teabag
    offset: [-0.000644, -0.000656, 0.028001]
    orientation: [1.0, -8.8e-05, -0.000329, 8.1e-05]
    gripper_command: 0.08
    rest: [-0.398093, 0.478433, -0.099559, -2.261567, 0.106497, 2.738393, 0.20263]
    duration: 0.8
    spread: 0.000419
    instances: 3
    spreads: {world: 0.019232, start: 0.013293, teabag: 0.000419, cup: 0.025092, kettle: 0.023164, hand: 0.030583}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff18/m22:
    primitive: m22
    frame: cup
    offset: [0.00018, -7.8e-05, 0.001546]
    orientation: [1.0, -3.0e-06, -0.000229, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.014389, 0.390325, -0.004656, -2.345222, 0.004536, 2.735053, 0.760918]
    duration: 1.04
    spread: 0.000489
    instances: 17
    spreads: {world: 0.047006, start: 0.03169, teabag: 0.003382, cup: 0.000489, kettle: 0.002534, hand: 0.063609}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff18/m30:
    primitive: m30
    frame: teabag
    offset: [0.001682, -0.000968, 0.027799]
    orientation: [1.0, -9.6e-05, -0.000291, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.429182, 0.505065, -0.108708, -2.21857, 0.123305, 2.717176, 0.15008]
    duration: 1.72
    spread: 0.002385
    instances: 21
    spreads: {world: 0.025608, start: 0.025508, teabag: 0.002385, cup: 0.035338, kettle: 0.063158, hand: 0.048166}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff19/m24:
    primitive: m24
    frame: start
    offset: [2.9e-05, 4.5e-05, -8.6e-05]
    orientation: [1.0, 2.4e-05, -0.00019, 7.0e-06]
    gripper_command: 0.0
    rest: [-0.012735, 0.384115, -0.001837, -2.358303, 0.001807, 2.742081, 0.769397]
    duration: 0.52
    spread: 0.000242
    instances: 34
    spreads: {world: 0.034517, start: 0.000242, kettle: 0.002513, hand: 0.054205}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff19/m25:
    primitive: m25
    frame: start
    offset: [-7.2e-05, 6.0e-05, 1.2e-05]
    orientation: [1.0, 2.3e-05, -0.000199, 2.0e-05]
    gripper_command: 0.0
    rest: [-0.016774, 0.352823, -0.00333, -2.417079, 0.003101, 2.769486, 0.762674]
    duration: 0.48
    spread: 7.2e-05
    instances: 3
    spreads: {world: 0.010363, start: 7.2e-05, kettle: 0.00248, hand: 0.055971}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff20/m25:
    primitive: m25
    frame: start
    offset: [0.000107, 7.8e-05, 0.0031]
    orientation: [1.0, 3.0e-06, -0.000221, 3.0e-06]
    gripper_command: 0.0
    rest: [-0.012757, 0.377294, -0.001785, -2.357901, 0.00171, 2.735763, 0.769694]
    duration: 0.28
    spread: 0.00096
    instances: 26
    spreads: {world: 0.034286, start: 0.00096, kettle: 0.003239, hand: 0.050821}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff20/m32:
    primitive: m32
    frame: start
    offset: [0.000135, 4.0e-06, 0.00118]
    orientation: [1.0, -6.0e-06, -0.00024, 1.0e-05]
    gripper_command: 0.0
    rest: [-0.032998, 0.354007, -0.006574, -2.409804, 0.006024, 2.761608, 0.740594]
    duration: 0.16
    spread: 0.000522
    instances: 9
    spreads: {world: 0.015146, start: 0.000522, kettle: 0.002619, hand: 0.061148}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff20/m33:
    primitive: m33
    frame: start
    offset: [2.0e-05, -6.8e-05, 0.003772]
    orientation: [1.0, 8.0e-06, -0.000187, -1.4e-05]
    gripper_command: 0.0
    rest: [0.047848, 0.445491, 0.006992, -2.234245, -0.006118, 2.679321, 0.845327]
    duration: 0.24
    spread: 0.001573
    instances: 8
    spreads: {world: 0.045137, start: 0.001573, kettle: 0.003469, hand: 0.089444}
    keeps: {teabag_cup_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff21/m26:
    primitive: m26
    frame: hand
    offset: [-0.004882, -0.000149, 0.126093]
    orientation: [1.0, -1.6e-05, 0.000402, 0.0]
    gripper_command: 0.0
    rest: [0.02138, 0.513788, 0.006801, -1.313211, -0.003717, 1.835791, 0.815855]
    duration: 1.4
    spread: 0.001364
    instances: 26
    spreads: {world: 0.044676, start: 0.047111, kettle: 0.04728, hand: 0.001364}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff22/m17:
    primitive: m17
    frame: start
    offset: [0.001145, 0.003849, 0.126482]
    orientation: [1.0, -0.000147, -0.000244, 0.000125]
    gripper_command: 0.0
    rest: [-0.474608, 0.228192, -0.096715, -2.287531, 0.036331, 2.514087, 0.189338]
    duration: 0.8
    spread: 0.001133
    instances: 3
    spreads: {world: 0.007621, start: 0.001133, cup: 0.046511, kettle: 0.077798, hand: 0.036767}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff22/m27:
    primitive: m27
    frame: hand
    offset: [-0.003125, -0.000323, 0.067778]
    orientation: [1.0, -1.5e-05, 0.000285, -6.0e-06]
    gripper_command: 0.0
    rest: [0.029298, 0.598828, 0.0057, -1.37465, -0.003577, 1.960529, 0.820364]
    duration: 0.76
    spread: 0.000717
    instances: 40
    spreads: {world: 0.048531, start: 0.00116, kettle: 0.08109, hand: 0.000717}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff23/m28:
    primitive: m28
    frame: start
    offset: [-0.002776, -0.000211, -0.000266]
    orientation: [1.0, -1.5e-05, 0.000285, -1.0e-06]
    gripper_command: 0.08
    rest: [0.027745, 0.55922, 0.005472, -1.397695, -0.003402, 1.945251, 0.820556]
    duration: 0.48
    spread: 0.00049
    instances: 34
    spreads: {world: 0.046694, start: 0.00049, kettle: 0.054555, hand: 0.001177}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff24/m21:
    primitive: m21
    frame: start
    offset: [-0.025094, -0.018975, 0.053894]
    orientation: [1.0, -2.7e-05, -0.000133, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.018745, -0.073677, -0.012908, -2.456836, -0.001455, 2.42158, 0.755364]
    duration: 1.2
    spread: 0.030151
    instances: 5
    spreads: {world: 0.031391, start: 0.030151, teabag: 0.041489, cup: 0.032343, kettle: 0.034052, hand: 0.05332}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff24/m29:
    primitive: m29
    frame: start
    offset: [-0.000396, -3.3e-05, 0.039515]
    orientation: [1.0, -1.8e-05, 0.000352, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028589, 0.542935, 0.006336, -1.325936, -0.003371, 1.859094, 0.82055]
    duration: 0.68
    spread: 0.000582
    instances: 48
    spreads: {world: 0.048161, start: 0.000582, teabag: 0.004179, cup: 0.00098, kettle: 0.063119, hand: 0.001247}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff25/m00:
    primitive: m00
    frame: world
    offset: [0.415115, 0.228843, 0.287936]
    orientation: [1.0, 0.000119, -7.3e-05, 2.6e-05]
    gripper_command: 0.08
    rest: [0.191293, -0.158198, 0.305528, -2.343707, 0.062701, 2.19512, 1.237414]
    duration: 1.08
    spread: 0.025879
    instances: 4
    spreads: {world: 0.025879, start: 0.025891, teabag: 0.056756, cup: 0.053712, kettle: 0.04634, hand: 0.043491}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff26/m02:
    primitive: m02
    frame: start
    offset: [1.2e-05, 0.00012, -0.001837]
    orientation: [1.0, 0.000229, -0.000271, -6.1e-05]
    gripper_command: 0.0
    rest: [0.290522, 0.138681, 0.19157, -2.460643, -0.050944, 2.596031, 1.324059]
    duration: 0.52
    spread: 0.000435
    instances: 16
    spreads: {world: 0.023766, start: 0.000435, teabag: 0.101205, cup: 0.035323, kettle: 0.001523, hand: 0.039712}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff28/m16:
    primitive: m16
    frame: start
    offset: [-0.000134, 0.000348, -0.020026]
    orientation: [1.0, -9.0e-05, -0.000294, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.517567, 0.544826, -0.029446, -2.222007, 0.04018, 2.765681, 0.204478]
    duration: 1.32
    spread: 0.000724
    instances: 7
    spreads: {world: 0.039286, start: 0.000724, teabag: 0.002297, cup: 0.080106, kettle: 0.087283, hand: 0.05997}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff29/m17:
    primitive: m17
    frame: start
    offset: [0.000676, 0.004269, 0.138823]
    orientation: [1.0, -0.000149, -0.000209, 0.00012]
    gripper_command: 0.0
    rest: [-0.446224, 0.233054, -0.082306, -2.258439, 0.030358, 2.48397, 0.223129]
    duration: 0.8
    spread: 0.005404
    instances: 19
    spreads: {world: 0.036999, start: 0.005404, cup: 0.077046, kettle: 0.088091, hand: 0.068526}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff30/m00:
    primitive: m00
    frame: kettle
    offset: [0.014064, -0.04007, 0.151954]
    orientation: [1.0, 9.8e-05, -5.5e-05, 5.4e-05]
    gripper_command: 0.08
    rest: [0.166207, 0.04511, 0.221037, -2.218258, -0.008701, 2.204658, 1.176458]
    duration: 1.06
    spread: 0.050775
    instances: 6
    spreads: {world: 0.061689, start: 0.061635, teabag: 0.066703, cup: 0.063291, kettle: 0.050775, hand: 0.071339}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff30/m18:
    primitive: m18
    frame: cup
    offset: [-0.001195, -0.003055, 0.115995]
    orientation: [1.0, -8.9e-05, -0.000156, 8.0e-06]
    gripper_command: 0.0
    rest: [-0.048874, 0.098224, 0.032848, -2.427328, -0.005294, 2.489416, 0.770521]
    duration: 0.68
    spread: 0.007541
    instances: 11
    spreads: {world: 0.025203, start: 0.041284, cup: 0.007541, kettle: 0.018251, hand: 0.042938}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff31/m19:
    primitive: m19
    frame: start
    offset: [-8.1e-05, 0.000489, -0.028763]
    orientation: [1.0, -0.000103, -0.000173, 2.5e-05]
    gripper_command: 0.0
    rest: [-0.047601, 0.180888, 0.010333, -2.379749, -0.002763, 2.561906, 0.75574]
    duration: 0.48
    spread: 0.0005
    instances: 5
    spreads: {world: 0.017054, start: 0.0005, cup: 0.003846, kettle: 0.040569, hand: 0.033682}
    keeps: {teabag_kettle_distance: 0.005289, cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289,
      kettle_hand_distance: 0.005289}
  aff32/m01:
    primitive: m01
    frame: kettle
    offset: [-0.000438, -0.001051, 0.013776]
    orientation: [1.0, 6.6e-05, -0.00025, -7.1e-05]
    gripper_command: 0.08
    rest: [0.26981, 0.151276, 0.211655, -2.440092, -0.059042, 2.586312, 1.284651]
    duration: 1.28
    spread: 0.003494
    instances: 8
    spreads: {world: 0.041197, start: 0.035652, teabag: 0.128168, cup: 0.044354, kettle: 0.003494, hand: 0.04151}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff33/m03:
    primitive: m03
    frame: start
    offset: [0.000359, -0.002147, 0.125064]
    orientation: [1.0, 0.000206, -0.000119, -5.3e-05]
    gripper_command: 0.0
    rest: [0.264243, 0.011196, 0.186723, -2.221569, -0.002346, 2.254123, 1.235878]
    duration: 1.16
    spread: 0.006763
    instances: 8
    spreads: {world: 0.011285, start: 0.006763, teabag: 0.047405, cup: 0.011285, hand: 0.011921}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff33/m21:
    primitive: m21
    frame: start
    offset: [-1.3e-05, 0.00837, 0.032826]
    orientation: [1.0, 9.0e-06, -0.000143, 2.0e-06]
    gripper_command: 0.08
    rest: [-0.012813, 0.107809, -0.000799, -2.363583, 6.9e-05, 2.471105, 0.769431]
    duration: 1.08
    spread: 0.009312
    instances: 5
    spreads: {world: 0.017647, start: 0.009312, teabag: 0.010902, cup: 0.011973, kettle: 0.021129, hand: 0.037003}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff35/m09:
    primitive: m09
    frame: cup
    offset: [-0.00018, 0.219496, 0.08531]
    orientation: [1.0, 0.000124, -0.000153, -0.000658]
    gripper_command: 0.0
    rest: [0.280655, 0.340167, 0.117777, -2.121704, -0.056401, 2.4593, 1.251118]
    duration: 1.3
    spread: 0.000349
    instances: 14
    spreads: {world: 0.043645, start: 0.005381, teabag: 0.004289, cup: 0.000349, hand: 0.056585}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff35/m14:
    primitive: m14
    frame: teabag
    offset: [-0.001706, 0.001539, 0.02739]
    orientation: [1.0, -7.9e-05, -0.000282, 8.3e-05]
    gripper_command: 0.08
    rest: [-0.363987, 0.486062, -0.076628, -2.252758, 0.088516, 2.736149, 0.263536]
    duration: 0.64
    spread: 0.004102
    instances: 4
    spreads: {world: 0.04167, start: 0.018493, teabag: 0.004102, cup: 0.038337, kettle: 0.035708, hand: 0.052171}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff35/m22:
    primitive: m22
    frame: cup
    offset: [-7.2e-05, -3.6e-05, 0.001607]
    orientation: [1.0, 3.0e-06, -0.000143, 4.0e-06]
    gripper_command: 0.08
    rest: [0.013878, 0.480702, 0.000586, -2.170522, -0.00061, 2.653879, 0.800241]
    duration: 0.78
    spread: 0.000509
    instances: 6
    spreads: {world: 0.017099, start: 0.031189, teabag: 0.031088, cup: 0.000509, kettle: 0.002565, hand: 0.054593}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff36/m15:
    primitive: m15
    frame: start
    offset: [-0.000122, -0.000301, -0.018883]
    orientation: [1.0, -7.9e-05, -0.000342, 9.3e-05]
    gripper_command: 0.08
    rest: [-0.406146, 0.525428, -0.053447, -2.257077, 0.076097, 2.781451, 0.260837]
    duration: 0.36
    spread: 0.000538
    instances: 11
    spreads: {world: 0.043039, start: 0.000538, teabag: 0.002631, cup: 0.051227, kettle: 0.047828, hand: 0.055494}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff37/m16:
    primitive: m16
    frame: start
    offset: [4.1e-05, -7.2e-05, -0.002197]
    orientation: [1.0, -9.1e-05, -0.000334, 9.2e-05]
    gripper_command: 0.0
    rest: [-0.503001, 0.534998, -0.041372, -2.243435, 0.057443, 2.777131, 0.187633]
    duration: 0.52
    spread: 0.00079
    instances: 21
    spreads: {world: 0.016512, start: 0.00079, cup: 0.064994, kettle: 0.040223, hand: 0.048163}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff38/m26:
    primitive: m26
    frame: hand
    offset: [-0.005838, -0.001092, 0.126117]
    orientation: [1.0, -5.0e-06, 0.000408, -5.5e-05]
    gripper_command: 0.0
    rest: [0.086301, 0.563344, 0.035609, -1.290107, -0.018966, 1.854035, 0.9092]
    duration: 1.28
    spread: 0.001415
    instances: 21
    spreads: {world: 0.043722, start: 0.054934, kettle: 0.056612, hand: 0.001415}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff39/m00:
    primitive: m00
    frame: kettle
    offset: [-0.015341, 0.013025, 0.140296]
    orientation: [1.0, 8.1e-05, -9.1e-05, 2.1e-05]
    gripper_command: 0.08
    rest: [0.188908, -0.105659, 0.282356, -2.399335, 0.034394, 2.20001, 1.237266]
    duration: 1.16
    spread: 0.038211
    instances: 7
    spreads: {world: 0.054342, start: 0.054744, teabag: 0.101132, cup: 0.05333, kettle: 0.038211, hand: 0.076666}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff40/m01:
    primitive: m01
    frame: kettle
    offset: [0.000283, 2.0e-06, 0.014069]
    orientation: [1.0, 6.8e-05, -0.000248, -7.0e-05]
    gripper_command: 0.08
    rest: [0.270724, 0.147429, 0.203969, -2.441525, -0.059191, 2.584379, 1.291842]
    duration: 1.24
    spread: 0.002074
    instances: 23
    spreads: {world: 0.025769, start: 0.038025, teabag: 0.174061, cup: 0.06689, kettle: 0.002074, hand: 0.051913}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff42/m19:
    primitive: m19
    frame: start
    offset: [9.5e-05, 9.7e-05, -0.021459]
    orientation: [1.0, -9.7e-05, -0.000155, 2.4e-05]
    gripper_command: 0.0
    rest: [-0.03164, 0.220786, 0.015604, -2.313768, -0.004707, 2.525007, 0.769268]
    duration: 0.44
    spread: 0.005423
    instances: 10
    spreads: {world: 0.03902, start: 0.005423, cup: 0.007401, kettle: 0.085876, hand: 0.062991}
    keeps: {teabag_kettle_distance: 0.005289, cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289,
      kettle_hand_distance: 0.005289}
  aff43/m17:
    primitive: m17
    frame: start
    offset: [0.001375, 0.005825, 0.119282]
    orientation: [1.0, -0.000138, -0.000244, 0.000126]
    gripper_command: 0.0
    rest: [-0.470044, 0.255573, -0.07844, -2.28783, 0.034546, 2.524093, 0.210742]
    duration: 0.76
    spread: 0.007782
    instances: 19
    spreads: {world: 0.020357, start: 0.007782, cup: 0.037186, kettle: 0.044393, hand: 0.063154}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff44/m00:
    primitive: m00
    frame: kettle
    offset: [-0.001966, 0.013845, 0.169845]
    orientation: [1.0, 0.000141, -5.1e-05, 9.0e-06]
    gripper_command: 0.08
    rest: [0.223446, -0.089941, 0.329631, -2.252766, 0.032851, 2.160377, 1.320601]
    duration: 0.98
    spread: 0.033378
    instances: 4
    spreads: {world: 0.037463, start: 0.037435, teabag: 0.040008, cup: 0.040572, kettle: 0.033378, hand: 0.064978}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff44/m31:
    primitive: m31
    frame: kettle
    offset: [0.001403, -0.002829, 0.135381]
    orientation: [1.0, 0.000142, -0.000122, -4.8e-05]
    gripper_command: 0.08
    rest: [0.240076, -0.056542, 0.249189, -2.345691, 0.017332, 2.248499, 1.272806]
    duration: 0.92
    spread: 0.046576
    instances: 25
    spreads: {world: 0.062231, start: 0.051926, teabag: 0.071431, cup: 0.059477, kettle: 0.046576, hand: 0.072761}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff45/m06:
    primitive: m06
    frame: start
    offset: [-3.4e-05, -0.125337, 0.072525]
    orientation: [-0.791813, 3.7e-05, 2.0e-06, 0.610763]
    gripper_command: 0.0
    rest: [-0.373021, 0.353242, 0.074612, -2.049696, 1.139804, 1.524054, -0.077649]
    duration: 2.24
    spread: 0.001451
    instances: 11
    spreads: {world: 0.049255, start: 0.001451, teabag: 0.005726, cup: 0.005202, hand: 0.060803}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff46/m06:
    primitive: m06
    frame: start
    offset: [1.7e-05, -0.12764, 0.072804]
    orientation: [-0.786422, -1.6e-05, 1.1e-05, 0.61769]
    gripper_command: 0.0
    rest: [-0.36087, 0.345923, -0.115311, -2.048074, 1.086611, 1.420048, -0.141296]
    duration: 2.4
    spread: 0.002362
    instances: 3
    spreads: {world: 0.003139, start: 0.002362, teabag: 0.003205, cup: 0.003131, hand: 0.003139}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff46/m07:
    primitive: m07
    frame: start
    offset: [-0.00063, 0.000501, 0.014839]
    orientation: [-0.794875, 7.8e-05, 0.000157, 0.606773]
    gripper_command: 0.0
    rest: [-0.412111, 0.306226, -0.03886, -2.065567, 1.063312, 1.438393, -0.109459]
    duration: 1.18
    spread: 0.002996
    instances: 4
    spreads: {world: 0.013429, start: 0.002996, teabag: 0.109422, cup: 0.006398, hand: 0.061623}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff47/m03:
    primitive: m03
    frame: start
    offset: [0.000416, -0.001318, 0.121571]
    orientation: [1.0, 0.000207, -0.000111, -3.6e-05]
    gripper_command: 0.0
    rest: [0.266891, -0.078019, 0.22147, -2.372056, 0.023545, 2.25705, 1.243905]
    duration: 1.2
    spread: 0.007949
    instances: 18
    spreads: {world: 0.025186, start: 0.007949, teabag: 0.172935, cup: 0.052411, hand: 0.046785}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff48/m12:
    primitive: m12
    frame: cup
    offset: [-0.00033, 0.219388, 0.134069]
    orientation: [1.0, 5.6e-05, -8.1e-05, -7.3e-05]
    gripper_command: 0.08
    rest: [0.296522, 0.302587, 0.114325, -2.026897, -0.038168, 2.326261, 1.224078]
    duration: 0.4
    spread: 0.000717
    instances: 33
    spreads: {world: 0.051412, start: 0.001972, teabag: 0.073833, cup: 0.000717, kettle: 0.00235, hand: 0.063559}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff48/m21:
    primitive: m21
    frame: start
    offset: [-7.7e-05, -0.000299, 0.029812]
    orientation: [1.0, 5.0e-06, -0.000154, -7.0e-06]
    gripper_command: 0.08
    rest: [0.025703, 0.128432, 0.031917, -2.354427, -0.003698, 2.472276, 0.84611]
    duration: 0.6
    spread: 0.000711
    instances: 8
    spreads: {world: 0.038329, start: 0.000711, teabag: 0.008246, cup: 0.007714, kettle: 0.058405, hand: 0.062748}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff49/m16:
    primitive: m16
    frame: start
    offset: [-5.2e-05, -6.9e-05, -0.002414]
    orientation: [1.0, -0.000103, -0.00033, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.498821, 0.544437, -0.040561, -2.222617, 0.056176, 2.765512, 0.202823]
    duration: 0.54
    spread: 0.000937
    instances: 4
    spreads: {world: 0.022339, start: 0.000937, teabag: 0.001035, cup: 0.051349, kettle: 0.093615, hand: 0.040149}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff50/m19:
    primitive: m19
    frame: start
    offset: [0.000864, 0.004137, -0.029586]
    orientation: [1.0, -0.000119, -0.000134, 2.9e-05]
    gripper_command: 0.0
    rest: [-0.008495, 0.238811, 0.036356, -2.253608, -0.012469, 2.496673, 0.831572]
    duration: 0.52
    spread: 0.001515
    instances: 25
    spreads: {world: 0.050321, start: 0.001515, cup: 0.006112, kettle: 0.010314, hand: 0.067502}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff51/m28:
    primitive: m28
    frame: start
    offset: [-0.003157, -7.9e-05, -0.000221]
    orientation: [1.0, -1.9e-05, 0.000297, 3.0e-06]
    gripper_command: 0.08
    rest: [0.020369, 0.593946, 0.004477, -1.37397, -0.00254, 1.968379, 0.810752]
    duration: 0.48
    spread: 0.000802
    instances: 7
    spreads: {world: 0.040479, start: 0.000802, kettle: 0.074153, hand: 0.001139}
    keeps: {kettle_hand_distance: 0.005289}
  aff54/m16:
    primitive: m16
    frame: start
    offset: [-0.0001, -0.000371, -0.018138]
    orientation: [1.0, -0.000104, -0.000363, 0.0001]
    gripper_command: 0.0
    rest: [-0.548342, 0.524828, -0.032419, -2.263308, 0.045138, 2.787076, 0.174849]
    duration: 0.96
    spread: 0.001753
    instances: 3
    spreads: {world: 0.003225, start: 0.001753, teabag: 0.003173, cup: 0.028702, kettle: 0.060237, hand: 0.035705}
    keeps: {teabag_hand_distance: 0.005289, cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289,
      kettle_hand_distance: 0.005289}
  aff55/m16:
    primitive: m16
    frame: teabag
    offset: [-0.000444, -5.8e-05, 0.007433]
    orientation: [1.0, -9.0e-05, -0.000292, 0.000103]
    gripper_command: 0.0
    rest: [-0.51713, 0.55129, -0.034369, -2.210038, 0.046827, 2.760308, 0.191123]
    duration: 0.76
    spread: 0.001028
    instances: 10
    spreads: {world: 0.032328, start: 0.003217, teabag: 0.001028, cup: 0.035361, kettle: 0.065264, hand: 0.058024}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff56/m03:
    primitive: m03
    frame: start
    offset: [0.001614, -0.002149, 0.136081]
    orientation: [1.0, 0.000226, -0.000119, -4.3e-05]
    gripper_command: 0.0
    rest: [0.314237, -0.086944, 0.226778, -2.321119, 0.03092, 2.222028, 1.332881]
    duration: 1.08
    spread: 0.007232
    instances: 13
    spreads: {world: 0.036299, start: 0.007232, teabag: 0.147875, cup: 0.044012, hand: 0.040991}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff56/m21:
    primitive: m21
    frame: start
    offset: [-0.00133, 0.002002, 0.031957]
    orientation: [1.0, -1.5e-05, -0.000112, -9.0e-06]
    gripper_command: 0.08
    rest: [0.04297, 0.183044, 0.02726, -2.240861, -0.007855, 2.426864, 0.861011]
    duration: 0.66
    spread: 0.003408
    instances: 4
    spreads: {world: 0.024743, start: 0.003408, teabag: 0.004774, cup: 0.005543, kettle: 0.054316, hand: 0.073257}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff57/m05:
    primitive: m05
    frame: start
    offset: [0.000755, -0.000625, -0.041361]
    orientation: [1.0, 8.4e-05, -2.5e-05, -0.000445]
    gripper_command: 0.0
    rest: [0.09511, 0.243018, 0.067328, -2.140114, -0.012858, 2.382639, 0.955039]
    duration: 0.72
    spread: 0.003163
    instances: 8
    spreads: {world: 0.035745, start: 0.003163, teabag: 0.088115, cup: 0.003264, hand: 0.072043}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff57/m09:
    primitive: m09
    frame: cup
    offset: [-0.000504, 0.219408, 0.089405]
    orientation: [0.999981, 9.1e-05, -0.000129, -0.006213]
    gripper_command: 0.0
    rest: [0.320512, 0.420856, 0.09124, -1.980078, -0.038489, 2.403353, 1.217292]
    duration: 1.08
    spread: 2.6e-05
    instances: 3
    spreads: {world: 0.000117, start: 0.006682, teabag: 0.001605, cup: 2.6e-05, hand: 0.000117}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff58/m15:
    primitive: m15
    frame: start
    offset: [0.000147, 0.0002, -0.017199]
    orientation: [1.0, -9.7e-05, -0.000343, 9.7e-05]
    gripper_command: 0.08
    rest: [-0.476798, 0.535048, -0.069988, -2.2177, 0.092262, 2.750835, 0.163896]
    duration: 0.4
    spread: 0.001396
    instances: 20
    spreads: {world: 0.011799, start: 0.001396, teabag: 0.003765, cup: 0.032538, kettle: 0.041987, hand: 0.050285}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff63/m21:
    primitive: m21
    frame: start
    offset: [-0.00486, 0.033175, 0.040878]
    orientation: [1.0, -2.7e-05, -0.000117, -2.2e-05]
    gripper_command: 0.08
    rest: [0.006641, 0.153004, 0.016908, -2.290087, -0.001461, 2.418641, 0.810002]
    duration: 1.02
    spread: 0.021482
    instances: 10
    spreads: {world: 0.034991, start: 0.021482, teabag: 0.035112, cup: 0.025862, kettle: 0.044546, hand: 0.055905}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff64/m06:
    primitive: m06
    frame: start
    offset: [0.000107, -0.127808, 0.072198]
    orientation: [-0.785605, 1.0e-05, 3.0e-06, 0.618728]
    gripper_command: 0.0
    rest: [-0.422331, 0.396839, 0.063962, -1.955653, 1.093704, 1.482034, -0.064023]
    duration: 2.04
    spread: 0.003714
    instances: 11
    spreads: {world: 0.044942, start: 0.003714, teabag: 0.017414, cup: 0.004562, hand: 0.055032}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff64/m07:
    primitive: m07
    frame: start
    offset: [-0.001454, 0.000221, 0.024889]
    orientation: [-0.791982, 0.000137, 0.000116, 0.610545]
    gripper_command: 0.0
    rest: [-0.501239, 0.40257, 0.087778, -1.886669, 1.071525, 1.481015, -0.010128]
    duration: 1.32
    spread: 0.003972
    instances: 3
    spreads: {world: 0.009083, start: 0.003972, teabag: 0.062104, cup: 0.007393, hand: 0.060466}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff65/m11:
    primitive: m11
    frame: cup
    offset: [-9.2e-05, 0.219554, 0.085479]
    orientation: [1.0, 5.0e-05, -0.000166, -6.7e-05]
    gripper_command: 0.08
    rest: [0.293578, 0.274728, 0.122615, -2.226846, -0.052618, 2.498189, 1.217567]
    duration: 0.52
    spread: 0.000572
    instances: 8
    spreads: {world: 0.031548, start: 0.00081, teabag: 0.069424, cup: 0.000572, hand: 0.05449}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff66/m06:
    primitive: m06
    frame: start
    offset: [5.8e-05, -0.125809, 0.072503]
    orientation: [-0.791006, 1.4e-05, 2.0e-06, 0.611809]
    gripper_command: 0.0
    rest: [-0.377187, 0.370281, -0.095577, -2.018983, 1.074944, 1.490991, -0.115449]
    duration: 2.12
    spread: 0.00453
    instances: 9
    spreads: {world: 0.025674, start: 0.00453, teabag: 0.05139, cup: 0.006935, hand: 0.050572}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff67/m09:
    primitive: m09
    frame: cup
    offset: [-0.000133, 0.219531, 0.088331]
    orientation: [0.999989, 0.000105, -0.000185, -0.004607]
    gripper_command: 0.0
    rest: [0.229026, 0.257189, 0.124978, -2.243627, -0.0399, 2.50112, 1.165949]
    duration: 1.24
    spread: 0.000415
    instances: 7
    spreads: {world: 0.000961, start: 0.005216, teabag: 0.000963, cup: 0.000415, hand: 0.001326}
    keeps: {teabag_cup_distance: 0.005289, teabag_hand_distance: 0.005289, cup_hand_distance: 0.005289}
  aff68/m21:
    primitive: m21
    frame: start
    offset: [-0.011626, 0.028193, 0.042438]
    orientation: [1.0, -4.3e-05, -0.000101, -3.4e-05]
    gripper_command: 0.08
    rest: [0.021077, 0.165429, 0.017199, -2.2234, -0.004692, 2.390151, 0.826895]
    duration: 0.94
    spread: 0.015811
    instances: 6
    spreads: {world: 0.037743, start: 0.015811, teabag: 0.030171, cup: 0.018487, kettle: 0.035422, hand: 0.056195}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff69/m24:
    primitive: m24
    frame: start
    offset: [1.2e-05, -0.000127, 1.6e-05]
    orientation: [1.0, -1.0e-06, -0.000175, 9.0e-06]
    gripper_command: 0.0
    rest: [-0.024077, 0.484936, -0.004123, -2.170211, 0.00401, 2.654808, 0.754345]
    duration: 0.46
    spread: 0.0002
    instances: 8
    spreads: {world: 0.017901, start: 0.0002, kettle: 0.002234, hand: 0.058397}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff71/m28:
    primitive: m28
    frame: start
    offset: [-0.00267, -0.000406, 5.5e-05]
    orientation: [1.0, -3.0e-06, 0.000251, -3.3e-05]
    gripper_command: 0.08
    rest: [0.090043, 0.55269, 0.02132, -1.450787, -0.012495, 2.001126, 0.899152]
    duration: 0.42
    spread: 0.000408
    instances: 4
    spreads: {world: 0.017891, start: 0.000408, kettle: 0.044261, hand: 0.000947}
    keeps: {teabag_cup_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff88/m17:
    primitive: m17
    frame: start
    offset: [0.000484, 0.003707, 0.117892]
    orientation: [1.0, -6.0e-05, -0.000234, 9.1e-05]
    gripper_command: 0.0
    rest: [-0.452286, 0.258004, -0.084294, -2.270062, 0.035696, 2.527276, 0.222806]
    duration: 0.84
    spread: 0.005851
    instances: 3
    spreads: {world: 0.008498, start: 0.005851, cup: 0.058447, kettle: 0.047474, hand: 0.038086}
    keeps: {cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
  aff92/m02:
    primitive: m02
    frame: start
    offset: [0.000143, 0.000217, -0.013848]
    orientation: [1.0, 3.1e-05, -0.000203, -6.9e-05]
    gripper_command: 0.0
    rest: [0.307051, 0.284641, 0.135729, -2.238777, -0.063681, 2.519729, 1.264923]
    duration: 0.78
    spread: 0.000624
    instances: 4
    spreads: {world: 0.017283, start: 0.000624, teabag: 0.03271, cup: 0.040429, kettle: 0.001546, hand: 0.046558}
    keeps: {teabag_cup_distance: 0.005289, teabag_kettle_distance: 0.005289, teabag_hand_distance: 0.005289,
      cup_kettle_distance: 0.005289, cup_hand_distance: 0.005289, kettle_hand_distance: 0.005289}
