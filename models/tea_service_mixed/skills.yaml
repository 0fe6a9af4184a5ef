format: skilligent.skills/1
skills:
  m00:
    primitive: m00
    frame: kettle
    offset: [-0.000575, 0.002184, 0.15541]
    orientation: [1.0, 0.000102, -5.7e-05, 2.6e-05]
    gripper_command: 0.08
    rest: [0.188908, -0.105659, 0.272083, -2.276648, 0.034394, 2.20001, 1.237266]
    duration: 1.04
    spread: 0.045957
    instances: 25
    spreads: {world: 0.050247, start: 0.050587, teabag: 0.082789, cup: 0.068621, kettle: 0.045957, hand: 0.081155}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m01:
    primitive: m01
    frame: kettle
    offset: [0.000272, -0.000414, 0.014083]
    orientation: [1.0, 6.9e-05, -0.000248, -7.2e-05]
    gripper_command: 0.08
    rest: [0.282855, 0.150285, 0.204304, -2.438301, -0.060193, 2.583038, 1.300727]
    duration: 1.3
    spread: 0.002544
    instances: 50
    spreads: {world: 0.035888, start: 0.049086, teabag: 0.15012, cup: 0.051269, kettle: 0.002544, hand: 0.04195}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m02:
    primitive: m02
    frame: start
    offset: [-1.9e-05, 9.1e-05, -0.001851]
    orientation: [1.0, 0.000179, -0.000254, -6.8e-05]
    gripper_command: 0.0
    rest: [0.30132, 0.154489, 0.188737, -2.438442, -0.060026, 2.588101, 1.298121]
    duration: 0.56
    spread: 0.000603
    instances: 50
    spreads: {world: 0.034864, start: 0.000603, teabag: 0.149576, cup: 0.050884, kettle: 0.001774, hand: 0.041365}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m03:
    primitive: m03
    frame: start
    offset: [0.001134, -0.002188, 0.126677]
    orientation: [1.0, 0.000214, -0.000123, -3.7e-05]
    gripper_command: 0.0
    rest: [0.269067, -0.095484, 0.221357, -2.340547, 0.029432, 2.251524, 1.243716]
    duration: 1.1
    spread: 0.011775
    instances: 50
    spreads: {world: 0.035966, start: 0.011775, teabag: 0.148641, cup: 0.05199, hand: 0.046451}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000271, -9.3e-05, 0.011667]
  m04:
    primitive: m04
    frame: cup
    offset: [6.2e-05, 0.110918, 0.127761]
    orientation: [1.0, 0.000123, -9.0e-05, -6.4e-05]
    gripper_command: 0.0
    rest: [0.107511, 0.104931, 0.090457, -2.29595, -0.014456, 2.382102, 0.990799]
    duration: 1.08
    spread: 0.00538
    instances: 50
    spreads: {world: 0.04676, start: 0.051887, teabag: 0.132732, cup: 0.00538, hand: 0.075761}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.00027, -0.000575, 0.011675]
  m05:
    primitive: m05
    frame: start
    offset: [7.9e-05, -4.2e-05, -0.001164]
    orientation: [1.0, 9.3e-05, -2.1e-05, -0.000787]
    gripper_command: 0.0
    rest: [0.106412, 0.106959, 0.08499, -2.332644, -0.012672, 2.438661, 0.985333]
    duration: 0.48
    spread: 0.001467
    instances: 50
    spreads: {world: 0.040526, start: 0.001467, teabag: 0.119932, cup: 0.003568, hand: 0.059804}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000258, 0.007312, 0.011684]
  m06:
    primitive: m06
    frame: start
    offset: [8.0e-06, -0.127367, 0.072215]
    orientation: [-0.78692, 3.0e-06, 3.0e-06, 0.617055]
    gripper_command: 0.0
    rest: [-0.361147, 0.344336, -0.109528, -2.04974, 1.096139, 1.476114, -0.128293]
    duration: 2.2
    spread: 0.003157
    instances: 50
    spreads: {world: 0.0414, start: 0.003157, teabag: 0.121882, cup: 0.004709, hand: 0.062047}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.00026, 0.00632, 0.011702]
  m07:
    primitive: m07
    frame: start
    offset: [-0.000824, 7.5e-05, 0.002279]
    orientation: [-0.788531, 9.6e-05, 0.000138, 0.614994]
    gripper_command: 0.0
    rest: [-0.41588, 0.335893, -0.038068, -2.053456, 1.075806, 1.483328, -0.110991]
    duration: 1.0
    spread: 0.001273
    instances: 50
    spreads: {world: 0.040871, start: 0.001273, teabag: 0.122185, cup: 0.005173, hand: 0.062481}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds:
      kettle: [0.000303, -0.008898, 0.012704]
  m08:
    primitive: m08
    frame: start
    offset: [-0.000121, 0.001813, 0.096868]
    orientation: [0.875564, -0.000174, -0.000368, -0.483102]
    gripper_command: 0.0
    rest: [-0.318599, 0.065764, -0.064582, -2.043874, 0.906748, 1.60691, 0.163431]
    duration: 0.68
    spread: 0.002037
    instances: 50
    spreads: {world: 0.036286, start: 0.002037, teabag: 0.117528, cup: 0.005735, hand: 0.065516}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000287, -0.0088, 0.012718]
  m09:
    primitive: m09
    frame: cup
    offset: [-8.5e-05, 0.219495, 0.087215]
    orientation: [0.999995, 0.00012, -0.000174, -0.003036]
    gripper_command: 0.0
    rest: [0.262914, 0.271427, 0.128777, -2.227789, -0.049612, 2.496869, 1.213822]
    duration: 1.28
    spread: 0.001725
    instances: 50
    spreads: {world: 0.04112, start: 0.00584, teabag: 0.118874, cup: 0.001725, hand: 0.060364}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000324, -0.004446, 0.014739]
  m10:
    primitive: m10
    frame: cup
    offset: [-6.2e-05, 0.219509, 0.085064]
    orientation: [1.0, 0.00012, -0.00018, -0.000262]
    gripper_command: 0.0
    rest: [0.258903, 0.265535, 0.126549, -2.24213, -0.054638, 2.503992, 1.229337]
    duration: 0.16
    spread: 0.000269
    instances: 25
    spreads: {world: 0.035889, start: 0.000776, teabag: 0.078719, cup: 0.000269, hand: 0.052675}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000291, 0.009723, 0.011643]
  m11:
    primitive: m11
    frame: cup
    offset: [-0.000118, 0.219367, 0.0789]
    orientation: [1.0, 5.2e-05, -0.000173, -6.6e-05]
    gripper_command: 0.08
    rest: [0.273566, 0.285261, 0.111832, -2.226812, -0.053491, 2.502831, 1.2178]
    duration: 0.44
    spread: 0.001799
    instances: 50
    spreads: {world: 0.041143, start: 0.001879, teabag: 0.118348, cup: 0.001799, hand: 0.060292}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000294, 0.009711, 0.011687]
  m12:
    primitive: m12
    frame: cup
    offset: [-0.000195, 0.219376, 0.134041]
    orientation: [1.0, 5.5e-05, -0.000127, -6.9e-05]
    gripper_command: 0.08
    rest: [0.265493, 0.188535, 0.124784, -2.208677, -0.03602, 2.386121, 1.200611]
    duration: 0.42
    spread: 0.000803
    instances: 50
    spreads: {world: 0.040829, start: 0.002656, teabag: 0.119111, cup: 0.000803, kettle: 0.002779, hand: 0.060107}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m13:
    primitive: m13
    frame: teabag
    offset: [0.008928, 0.002961, 0.142202]
    orientation: [1.0, -0.000102, -0.000152, 3.8e-05]
    gripper_command: 0.08
    rest: [-0.118736, 0.240721, -0.095181, -2.251571, 0.025535, 2.445449, 0.545651]
    duration: 1.2
    spread: 0.045746
    instances: 50
    spreads: {world: 0.148351, start: 0.118377, teabag: 0.045746, cup: 0.118628, kettle: 0.119305, hand: 0.146461}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m14:
    primitive: m14
    frame: teabag
    offset: [-0.000355, -0.000642, 0.027704]
    orientation: [1.0, -9.4e-05, -0.000323, 8.1e-05]
    gripper_command: 0.08
    rest: [-0.430662, 0.482101, -0.08992, -2.258802, 0.105923, 2.73577, 0.164816]
    duration: 0.68
    spread: 0.002642
    instances: 25
    spreads: {world: 0.04505, start: 0.043599, teabag: 0.002642, cup: 0.078744, kettle: 0.075627, hand: 0.053123}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m15:
    primitive: m15
    frame: start
    offset: [3.1e-05, 7.8e-05, -0.013894]
    orientation: [1.0, -9.6e-05, -0.000334, 9.5e-05]
    gripper_command: 0.08
    rest: [-0.470379, 0.52768, -0.065452, -2.237598, 0.087855, 2.749544, 0.174242]
    duration: 0.42
    spread: 0.005223
    instances: 50
    spreads: {world: 0.02751, start: 0.005223, teabag: 0.006201, cup: 0.050989, kettle: 0.077029, hand: 0.057749}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m16:
    primitive: m16
    frame: teabag
    offset: [-0.000112, -4.9e-05, 0.007402]
    orientation: [1.0, -9.1e-05, -0.00032, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.509512, 0.540927, -0.034866, -2.231104, 0.04708, 2.770592, 0.19642]
    duration: 0.72
    spread: 0.002391
    instances: 50
    spreads: {world: 0.024628, start: 0.005987, teabag: 0.002391, cup: 0.048784, kettle: 0.076704, hand: 0.05589}
    keeps: {teabag_hand_distance: 0.005411, cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds: {}
  m17:
    primitive: m17
    frame: start
    offset: [0.000873, 0.004934, 0.127014]
    orientation: [1.0, -0.000126, -0.000225, 0.000119]
    gripper_command: 0.0
    rest: [-0.454206, 0.237044, -0.083335, -2.27484, 0.032549, 2.500487, 0.21769]
    duration: 0.76
    spread: 0.011654
    instances: 50
    spreads: {world: 0.026964, start: 0.011654, cup: 0.051462, kettle: 0.077257, hand: 0.058819}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [-0.000112, -4.9e-05, 0.007402]
  m18:
    primitive: m18
    frame: cup
    offset: [-0.001128, -0.002457, 0.110999]
    orientation: [1.0, -9.5e-05, -0.000148, 1.7e-05]
    gripper_command: 0.0
    rest: [-0.047813, 0.136891, 0.035152, -2.361759, -0.008521, 2.476505, 0.770671]
    duration: 0.7
    spread: 0.00828
    instances: 50
    spreads: {world: 0.038905, start: 0.055354, cup: 0.00828, kettle: 0.041665, hand: 0.067069}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [1.3e-05, 0.004316, 0.007405]
  m19:
    primitive: m19
    frame: start
    offset: [0.00029, 0.001249, -0.029337]
    orientation: [1.0, -0.000109, -0.000169, 2.5e-05]
    gripper_command: 0.0
    rest: [-0.028061, 0.186096, 0.01406, -2.365086, -0.004342, 2.547253, 0.771077]
    duration: 0.48
    spread: 0.00417
    instances: 50
    spreads: {world: 0.039852, start: 0.00417, cup: 0.005845, kettle: 0.038177, hand: 0.061214}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [7.0e-06, -0.012565, 0.007381]
  m20:
    primitive: m20
    frame: start
    offset: [3.0e-05, -2.3e-05, 0.000956]
    orientation: [1.0, -2.0e-06, -0.000168, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.02133, 0.183896, 0.004019, -2.364838, -0.001016, 2.544784, 0.76921]
    duration: 0.44
    spread: 0.000227
    instances: 50
    spreads: {world: 0.039729, start: 0.000227, cup: 0.00603, kettle: 0.038239, hand: 0.061269}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [7.0e-06, -0.010593, 0.007399]
  m21:
    primitive: m21
    frame: start
    offset: [-0.001525, 0.007129, 0.033338]
    orientation: [1.0, -1.7e-05, -0.000124, -6.0e-06]
    gripper_command: 0.08
    rest: [0.009972, 0.144431, 0.015284, -2.314966, -0.002077, 2.431682, 0.812454]
    duration: 1.08
    spread: 0.03353
    instances: 50
    spreads: {world: 0.049062, start: 0.03353, teabag: 0.044585, cup: 0.03371, kettle: 0.050013, hand: 0.07238}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m22:
    primitive: m22
    frame: cup
    offset: [0.000194, -3.0e-06, 0.001592]
    orientation: [1.0, -2.0e-06, -0.000229, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.01368, 0.385562, -0.00435, -2.351768, 0.004055, 2.738051, 0.76433]
    duration: 1.0
    spread: 0.000599
    instances: 50
    spreads: {world: 0.042053, start: 0.045024, teabag: 0.004275, cup: 0.000599, kettle: 0.002687, hand: 0.06034}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m23:
    primitive: m23
    frame: cup
    offset: [0.000234, -3.1e-05, 0.001373]
    orientation: [1.0, -1.0e-06, -0.000228, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.014481, 0.3874, -0.003231, -2.351465, 0.003103, 2.741672, 0.765326]
    duration: 0.6
    spread: 0.000296
    instances: 50
    spreads: {world: 0.041634, start: 0.000592, teabag: 0.003677, cup: 0.000296, kettle: 0.002339, hand: 0.06014}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m24:
    primitive: m24
    frame: start
    offset: [2.1e-05, 3.8e-05, -9.3e-05]
    orientation: [1.0, 1.3e-05, -0.000174, 7.0e-06]
    gripper_command: 0.0
    rest: [-0.014836, 0.38759, -0.002794, -2.352056, 0.002659, 2.739112, 0.76562]
    duration: 0.48
    spread: 0.000248
    instances: 50
    spreads: {world: 0.041012, start: 0.000248, kettle: 0.002241, hand: 0.060195}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m25:
    primitive: m25
    frame: start
    offset: [3.6e-05, 2.3e-05, 0.001712]
    orientation: [1.0, 5.0e-06, -0.000215, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.014774, 0.38323, -0.00274, -2.353332, 0.002586, 2.736034, 0.765861]
    duration: 0.24
    spread: 0.001724
    instances: 50
    spreads: {world: 0.040907, start: 0.001724, kettle: 0.003334, hand: 0.060172}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000325, -2.0e-06, 0.001251]
  m26:
    primitive: m26
    frame: hand
    offset: [-0.005253, -0.000255, 0.126115]
    orientation: [1.0, -1.3e-05, 0.000408, -7.0e-06]
    gripper_command: 0.0
    rest: [0.028336, 0.537502, 0.007942, -1.28159, -0.004318, 1.83553, 0.821148]
    duration: 1.38
    spread: 0.001426
    instances: 50
    spreads: {world: 0.047812, start: 0.059596, kettle: 0.060256, hand: 0.001426}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000264, 0.0, 0.00126]
  m27:
    primitive: m27
    frame: hand
    offset: [-0.002977, -0.000264, 0.067757]
    orientation: [1.0, -1.2e-05, 0.000273, -7.0e-06]
    gripper_command: 0.0
    rest: [0.029028, 0.583099, 0.006523, -1.376974, -0.003712, 1.948532, 0.820917]
    duration: 0.8
    spread: 0.00073
    instances: 50
    spreads: {world: 0.048427, start: 0.001161, kettle: 0.067335, hand: 0.00073}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000238, -0.004175, 0.001256]
  m28:
    primitive: m28
    frame: start
    offset: [-0.002856, -0.000227, -0.000183]
    orientation: [1.0, -1.4e-05, 0.000286, -3.0e-06]
    gripper_command: 0.08
    rest: [0.029031, 0.573393, 0.006318, -1.395501, -0.003546, 1.955624, 0.820591]
    duration: 0.48
    spread: 0.000532
    instances: 50
    spreads: {world: 0.047997, start: 0.000532, kettle: 0.067617, hand: 0.001218}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000234, -0.00559, 0.001253]
  m29:
    primitive: m29
    frame: start
    offset: [-0.000382, -2.5e-05, 0.039371]
    orientation: [1.0, -1.7e-05, 0.000352, -4.0e-06]
    gripper_command: 0.08
    rest: [0.028678, 0.543256, 0.006334, -1.335276, -0.003376, 1.871252, 0.820632]
    duration: 0.62
    spread: 0.000748
    instances: 50
    spreads: {world: 0.048152, start: 0.000748, teabag: 0.004689, cup: 0.001351, kettle: 0.067914, hand: 0.001465}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m30:
    primitive: m30
    frame: teabag
    offset: [0.001179, -0.000629, 0.027799]
    orientation: [1.0, -9.7e-05, -0.000318, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.437276, 0.500354, -0.109613, -2.224181, 0.124364, 2.718502, 0.130091]
    duration: 1.72
    spread: 0.00255
    instances: 25
    spreads: {world: 0.026674, start: 0.026718, teabag: 0.00255, cup: 0.043254, kettle: 0.035422, hand: 0.064649}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m31:
    primitive: m31
    frame: kettle
    offset: [0.001403, -0.002829, 0.141678]
    orientation: [1.0, 0.000144, -0.000114, -4.8e-05]
    gripper_command: 0.08
    rest: [0.240076, -0.056547, 0.249189, -2.345691, 0.017333, 2.244776, 1.272806]
    duration: 0.88
    spread: 0.047691
    instances: 25
    spreads: {world: 0.062797, start: 0.057276, teabag: 0.081036, cup: 0.06002, kettle: 0.047691, hand: 0.074287}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  m32:
    primitive: m32
    frame: start
    offset: [6.9e-05, -8.0e-06, 0.000696]
    orientation: [1.0, 3.0e-06, -0.000177, 1.0e-05]
    gripper_command: 0.0
    rest: [-0.012824, 0.44809, -0.002291, -2.233939, 0.002211, 2.72486, 0.768673]
    duration: 0.12
    spread: 0.000746
    instances: 25
    spreads: {world: 0.040209, start: 0.000746, kettle: 0.003246, hand: 0.065217}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000124, -0.000212, 0.001229]
  m33:
    primitive: m33
    frame: start
    offset: [-4.1e-05, -2.5e-05, 0.009827]
    orientation: [1.0, -2.0e-06, -0.000198, 4.0e-06]
    gripper_command: 0.0
    rest: [-0.012898, 0.434291, -0.002243, -2.234562, 0.001942, 2.680375, 0.768806]
    duration: 0.28
    spread: 0.005148
    instances: 25
    spreads: {world: 0.041072, start: 0.005148, kettle: 0.00707, hand: 0.06416}
    keeps: {teabag_cup_distance: 0.005411, cup_kettle_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000104, -0.000308, 0.001227]
  m34:
    primitive: m34
    frame: start
    offset: [-2.0e-06, -2.0e-06, 0.000784]
    orientation: [1.0, -1.8e-05, 0.000344, -5.0e-06]
    gripper_command: 0.08
    rest: [0.02916, 0.563046, 0.007186, -1.334254, -0.003494, 1.881594, 0.820813]
    duration: 0.2
    spread: 0.000778
    instances: 25
    spreads: {world: 0.048263, start: 0.000778, teabag: 0.004749, cup: 0.001188, kettle: 0.064989, hand: 0.001326}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff00/m01:
    primitive: m01
    frame: kettle
    offset: [0.00014, -0.000133, 0.014176]
    orientation: [1.0, 7.0e-05, -0.000248, -7.2e-05]
    gripper_command: 0.08
    rest: [0.288563, 0.145639, 0.199216, -2.442263, -0.064915, 2.58067, 1.305949]
    duration: 1.36
    spread: 0.001889
    instances: 11
    spreads: {world: 0.033574, start: 0.046941, teabag: 0.087016, cup: 0.040492, kettle: 0.001889, hand: 0.035821}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff00/m14:
    primitive: m14
    frame: teabag
    offset: [6.0e-05, -0.000879, 0.027653]
    orientation: [1.0, -7.0e-05, -0.000282, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.330254, 0.479506, -0.07058, -2.264381, 0.082381, 2.74134, 0.322573]
    duration: 0.7
    spread: 0.001753
    instances: 4
    spreads: {world: 0.010594, start: 0.027645, teabag: 0.001753, cup: 0.009629, kettle: 0.008703, hand: 0.024657}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff00/m22:
    primitive: m22
    frame: cup
    offset: [0.00026, 3.4e-05, 0.00183]
    orientation: [1.0, 0.0, -0.000231, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.022481, 0.382602, -0.008302, -2.359158, 0.007835, 2.741264, 0.748506]
    duration: 1.06
    spread: 0.000804
    instances: 18
    spreads: {world: 0.019108, start: 0.038029, teabag: 0.006022, cup: 0.000804, kettle: 0.003772, hand: 0.061181}
    keeps: {teabag_kettle_distance: 0.005411, cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds: {}
  aff01/m01:
    primitive: m01
    frame: kettle
    offset: [0.000861, -0.00137, 0.013644]
    orientation: [1.0, 8.4e-05, -0.00026, -7.1e-05]
    gripper_command: 0.08
    rest: [0.277724, 0.146452, 0.222575, -2.442248, -0.05276, 2.584971, 1.30029]
    duration: 1.36
    spread: 0.002248
    instances: 3
    spreads: {world: 0.02413, start: 0.029242, teabag: 0.066507, cup: 0.026185, kettle: 0.002248, hand: 0.021685}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff01/m19:
    primitive: m19
    frame: start
    offset: [0.00018, 0.00102, -0.029103]
    orientation: [1.0, -0.000112, -0.000171, 2.0e-05]
    gripper_command: 0.0
    rest: [-0.040219, 0.181375, 0.011139, -2.376819, -0.002859, 2.555548, 0.76186]
    duration: 0.46
    spread: 0.000754
    instances: 8
    spreads: {world: 0.018394, start: 0.000754, cup: 0.002579, kettle: 0.050724, hand: 0.030132}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [-0.000297, -0.012886, 0.007299]
  aff02/m02:
    primitive: m02
    frame: start
    offset: [-1.3e-05, 3.3e-05, -0.00142]
    orientation: [1.0, 0.00018, -0.000262, -6.6e-05]
    gripper_command: 0.0
    rest: [0.302669, 0.136488, 0.198089, -2.463904, -0.050579, 2.596944, 1.344055]
    duration: 0.52
    spread: 0.00037
    instances: 19
    spreads: {world: 0.029391, start: 0.00037, teabag: 0.093923, cup: 0.034609, hand: 0.038627}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff03/m03:
    primitive: m03
    frame: start
    offset: [0.001668, -0.002191, 0.117824]
    orientation: [1.0, 0.000233, -0.000134, -1.1e-05]
    gripper_command: 0.0
    rest: [0.228123, -0.138181, 0.215842, -2.419082, 0.039776, 2.269545, 1.200415]
    duration: 1.08
    spread: 0.003472
    instances: 6
    spreads: {world: 0.013643, start: 0.003472, teabag: 0.064312, cup: 0.01361, hand: 0.018513}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-0.000349, 9.8e-05, 0.011798]
  aff04/m04:
    primitive: m04
    frame: cup
    offset: [-0.00011, 0.110385, 0.127562]
    orientation: [1.0, 0.000123, -9.2e-05, -6.3e-05]
    gripper_command: 0.0
    rest: [0.107389, 0.108636, 0.088731, -2.31462, -0.012548, 2.407611, 0.990631]
    duration: 1.14
    spread: 0.004891
    instances: 44
    spreads: {world: 0.043005, start: 0.042777, teabag: 0.078142, cup: 0.004891, hand: 0.068827}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.00019, -0.000793, 0.011743]
  aff04/m05:
    primitive: m05
    frame: cup
    offset: [-0.000548, 0.109579, 0.12633]
    orientation: [1.0, 8.0e-05, -4.0e-06, -0.000659]
    gripper_command: 0.0
    rest: [0.141549, 0.076166, 0.107533, -2.375061, -0.012356, 2.450553, 1.040552]
    duration: 1.16
    spread: 0.002436
    instances: 9
    spreads: {world: 0.008215, start: 0.043306, teabag: 0.006929, cup: 0.002436, hand: 0.006083}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000654, -0.005895, 0.011482]
  aff04/m09:
    primitive: m09
    frame: cup
    offset: [-5.5e-05, 0.219638, 0.085438]
    orientation: [1.0, 0.000122, -0.00017, -0.000566]
    gripper_command: 0.0
    rest: [0.235902, 0.244242, 0.135882, -2.269694, -0.051872, 2.511926, 1.194488]
    duration: 1.4
    spread: 0.000451
    instances: 8
    spreads: {world: 0.012695, start: 0.005499, teabag: 0.035731, cup: 0.000451, hand: 0.03137}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000878, -0.004197, 0.014815]
  aff05/m04:
    primitive: m04
    frame: start
    offset: [-0.000864, -0.003798, -0.000387]
    orientation: [1.0, 0.000162, -7.0e-05, -7.6e-05]
    gripper_command: 0.0
    rest: [0.275459, 0.093162, 0.158495, -2.110436, -0.017812, 2.200777, 1.229007]
    duration: 0.04
    spread: 0.001274
    instances: 4
    spreads: {world: 0.005998, start: 0.001274, teabag: 0.005999, cup: 0.005998, kettle: 0.003569, hand: 0.005998}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      kettle: [0.001242, 0.000199, 0.010949]
  aff05/m05:
    primitive: m05
    frame: start
    offset: [4.1e-05, -1.0e-06, -0.000622]
    orientation: [1.0, 0.000101, -1.9e-05, -0.000911]
    gripper_command: 0.0
    rest: [0.102332, 0.100031, 0.089177, -2.342807, -0.01215, 2.443572, 0.986873]
    duration: 0.28
    spread: 0.000614
    instances: 30
    spreads: {world: 0.018587, start: 0.000614, teabag: 0.073949, cup: 0.00381, hand: 0.061488}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      kettle: [-8.1e-05, 0.007272, 0.011869]
  aff05/m10:
    primitive: m10
    frame: cup
    offset: [-6.0e-05, 0.219528, 0.085117]
    orientation: [1.0, 0.000122, -0.000176, -0.000268]
    gripper_command: 0.0
    rest: [0.255507, 0.265141, 0.122034, -2.241149, -0.053203, 2.503589, 1.218023]
    duration: 0.16
    spread: 0.000247
    instances: 22
    spreads: {world: 0.036934, start: 0.000601, teabag: 0.064061, cup: 0.000247, hand: 0.064}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      kettle: [0.000435, 0.009713, 0.011692]
  aff05/m15:
    primitive: m15
    frame: start
    offset: [0.0, 0.000356, -0.002445]
    orientation: [1.0, -9.8e-05, -0.000281, 9.2e-05]
    gripper_command: 0.08
    rest: [-0.479358, 0.494338, -0.061026, -2.23592, 0.071062, 2.730011, 0.179971]
    duration: 0.44
    spread: 0.00236
    instances: 11
    spreads: {world: 0.049226, start: 0.00236, teabag: 0.003275, cup: 0.027524, kettle: 0.084292, hand: 0.055609}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff05/m19:
    primitive: m19
    frame: start
    offset: [0.0, 4.1e-05, 0.0]
    orientation: [1.0, -9.2e-05, -0.000172, 1.7e-05]
    gripper_command: 0.0
    rest: [-0.029502, 0.135379, -0.004018, -2.418179, 0.000913, 2.552343, 0.744125]
    duration: 0.56
    spread: 2.4e-05
    instances: 7
    spreads: {world: 0.010113, start: 2.4e-05, cup: 0.007542, kettle: 0.011776, hand: 0.059991}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_kettle_distance: 0.005411,
      cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [-0.00045, -0.008496, 0.007466]
  aff05/m23:
    primitive: m23
    frame: cup
    offset: [0.000264, -3.6e-05, 0.001373]
    orientation: [1.0, -1.0e-06, -0.00023, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.016285, 0.383487, -0.003792, -2.358547, 0.00353, 2.741959, 0.761991]
    duration: 0.6
    spread: 0.000264
    instances: 44
    spreads: {world: 0.035883, start: 0.000479, teabag: 0.00367, cup: 0.000264, kettle: 0.002387, hand: 0.053329}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff05/m24:
    primitive: m24
    frame: cup
    offset: [-3.7e-05, 0.000152, 0.001263]
    orientation: [1.0, -0.0, -0.00017, 7.0e-06]
    gripper_command: 0.08
    rest: [-0.01622, 0.479456, -0.003926, -2.180175, 0.003657, 2.659321, 0.762095]
    duration: 0.08
    spread: 0.00036
    instances: 5
    spreads: {world: 0.068511, start: 0.00055, teabag: 0.051883, cup: 0.00036, kettle: 0.003313, hand: 0.093727}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff05/m25:
    primitive: m25
    frame: start
    offset: [-1.0e-06, -2.1e-05, -6.4e-05]
    orientation: [1.0, 1.8e-05, -0.000126, -3.0e-06]
    gripper_command: 0.0
    rest: [0.038979, 0.451676, 0.004748, -2.233132, -0.004567, 2.684922, 0.832515]
    duration: 0.04
    spread: 0.000227
    instances: 14
    spreads: {world: 0.049876, start: 0.000227, kettle: 0.003321, hand: 0.070476}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.00017, -8.1e-05, 0.001195]
  aff05/m32:
    primitive: m32
    frame: start
    offset: [2.2e-05, -8.0e-06, 0.000124]
    orientation: [1.0, 6.0e-06, -0.00017, 6.0e-06]
    gripper_command: 0.0
    rest: [-0.012609, 0.450997, -0.001801, -2.233778, 0.001687, 2.685676, 0.769653]
    duration: 0.08
    spread: 0.000338
    instances: 17
    spreads: {world: 0.0397, start: 0.000338, kettle: 0.002679, hand: 0.062433}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000124, -0.000132, 0.001229]
  aff05/m33:
    primitive: m33
    frame: start
    offset: [-4.1e-05, 4.4e-05, 0.009131]
    orientation: [1.0, -2.0e-06, -0.00024, 6.0e-06]
    gripper_command: 0.0
    rest: [-0.032133, 0.368898, -0.006529, -2.359104, 0.005465, 2.718681, 0.739497]
    duration: 0.28
    spread: 0.00164
    instances: 9
    spreads: {world: 0.056619, start: 0.00164, kettle: 0.004038, hand: 0.046767}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, cup_kettle_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000104, -0.000452, 0.001211]
  aff05/m34:
    primitive: m34
    frame: start
    offset: [-1.0e-06, -1.0e-06, 0.000183]
    orientation: [1.0, -6.0e-06, 0.000335, -3.3e-05]
    gripper_command: 0.08
    rest: [0.084241, 0.525998, 0.020112, -1.358407, -0.010703, 1.901594, 0.891045]
    duration: 0.14
    spread: 0.000177
    instances: 18
    spreads: {world: 0.023231, start: 0.000177, teabag: 0.004866, cup: 0.001151, kettle: 0.057341, hand: 0.001174}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff06/m06:
    primitive: m06
    frame: start
    offset: [-8.0e-06, -0.128063, 0.072199]
    orientation: [-0.784757, -5.0e-06, 9.0e-06, 0.619804]
    gripper_command: 0.0
    rest: [-0.264696, 0.281791, -0.157602, -2.165335, 1.105243, 1.452967, -0.160246]
    duration: 2.26
    spread: 0.002575
    instances: 10
    spreads: {world: 0.018966, start: 0.002575, teabag: 0.018196, cup: 0.004041, hand: 0.024511}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000169, 0.008142, 0.011702]
  aff07/m07:
    primitive: m07
    frame: start
    offset: [-0.000824, 4.2e-05, 0.002077]
    orientation: [-0.786838, 9.4e-05, 0.000136, 0.61716]
    gripper_command: 0.0
    rest: [-0.413265, 0.328964, -0.041623, -2.055824, 1.087517, 1.485983, -0.120933]
    duration: 0.96
    spread: 0.0011
    instances: 43
    spreads: {world: 0.037406, start: 0.0011, teabag: 0.170649, cup: 0.004807, hand: 0.050986}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      kettle: [2.4e-05, -0.008796, 0.012707]
  aff08/m03:
    primitive: m03
    frame: start
    offset: [0.001904, -0.00287, 0.145739]
    orientation: [1.0, 0.000283, -0.000116, -3.5e-05]
    gripper_command: 0.0
    rest: [0.273953, -0.115871, 0.240396, -2.324364, 0.035209, 2.203683, 1.276178]
    duration: 1.02
    spread: 0.001274
    instances: 4
    spreads: {world: 0.019457, start: 0.001274, teabag: 0.04165, cup: 0.024007, hand: 0.021862}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.001006, -0.000942, 0.011734]
  aff08/m08:
    primitive: m08
    frame: start
    offset: [-0.000121, 0.001813, 0.096868]
    orientation: [0.875564, -0.000174, -0.000368, -0.483102]
    gripper_command: 0.0
    rest: [-0.318599, 0.065764, -0.064582, -2.043874, 0.906748, 1.60691, 0.163431]
    duration: 0.68
    spread: 0.002037
    instances: 50
    spreads: {world: 0.036286, start: 0.002037, teabag: 0.117528, cup: 0.005735, hand: 0.065516}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000287, -0.0088, 0.012718]
  aff09/m09:
    primitive: m09
    frame: cup
    offset: [1.8e-05, 0.21946, 0.087462]
    orientation: [0.999995, 0.000128, -0.00019, -0.003244]
    gripper_command: 0.0
    rest: [0.264768, 0.256086, 0.156127, -2.256856, -0.053963, 2.506633, 1.253283]
    duration: 1.24
    spread: 0.001211
    instances: 16
    spreads: {world: 0.014937, start: 0.005503, teabag: 0.043927, cup: 0.001211, hand: 0.030225}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-0.00029, -0.004433, 0.01468]
  aff10/m11:
    primitive: m11
    frame: cup
    offset: [-0.000197, 0.219352, 0.078828]
    orientation: [1.0, 5.1e-05, -0.000173, -6.6e-05]
    gripper_command: 0.08
    rest: [0.266439, 0.293954, 0.109067, -2.213773, -0.05493, 2.501254, 1.21944]
    duration: 0.44
    spread: 0.001556
    instances: 32
    spreads: {world: 0.047227, start: 0.001338, teabag: 0.163553, cup: 0.001556, hand: 0.050837}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.00031, 0.00966, 0.011695]
  aff11/m12:
    primitive: m12
    frame: cup
    offset: [-0.000149, 0.219468, 0.133942]
    orientation: [1.0, 4.9e-05, -0.00013, -6.2e-05]
    gripper_command: 0.08
    rest: [0.2476, 0.171578, 0.131305, -2.223443, -0.032049, 2.3921, 1.181986]
    duration: 0.4
    spread: 0.000807
    instances: 19
    spreads: {world: 0.015484, start: 0.002892, teabag: 0.051858, cup: 0.000807, kettle: 0.003522, hand: 0.038098}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff11/m21:
    primitive: m21
    frame: start
    offset: [0.022908, -0.000871, 0.047667]
    orientation: [1.0, -1.0e-05, -0.000129, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.015719, 0.142538, -0.006485, -2.280298, 0.001163, 2.417688, 0.762274]
    duration: 1.24
    spread: 0.033147
    instances: 6
    spreads: {world: 0.041508, start: 0.033147, teabag: 0.0351, cup: 0.034833, kettle: 0.036739, hand: 0.057898}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff12/m13:
    primitive: m13
    frame: kettle
    offset: [-0.003606, -0.218588, 0.049096]
    orientation: [1.0, -7.6e-05, -0.000118, 4.0e-06]
    gripper_command: 0.08
    rest: [0.024714, 0.230586, -0.004036, -2.252105, 0.001497, 2.432708, 0.800924]
    duration: 1.16
    spread: 0.045776
    instances: 23
    spreads: {world: 0.077343, start: 0.045988, teabag: 0.053298, cup: 0.046409, kettle: 0.045776, hand: 0.096623}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff13/m13:
    primitive: m13
    frame: teabag
    offset: [0.014241, 0.015899, 0.146252]
    orientation: [1.0, -0.000191, -0.000182, 9.0e-05]
    gripper_command: 0.08
    rest: [-0.308365, 0.243581, -0.215773, -2.234756, 0.0828, 2.452305, 0.204189]
    duration: 1.14
    spread: 0.032525
    instances: 14
    spreads: {world: 0.0443, start: 0.041867, teabag: 0.032525, cup: 0.041721, kettle: 0.039675, hand: 0.05464}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff13/m14:
    primitive: m14
    frame: teabag
    offset: [0.000483, 0.000123, 0.027751]
    orientation: [1.0, -9.6e-05, -0.000313, 8.3e-05]
    gripper_command: 0.08
    rest: [-0.442723, 0.488446, -0.095164, -2.251427, 0.10978, 2.734269, 0.157667]
    duration: 0.68
    spread: 0.00283
    instances: 9
    spreads: {world: 0.026044, start: 0.038387, teabag: 0.00283, cup: 0.029463, kettle: 0.029522, hand: 0.040459}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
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
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff14/m16:
    primitive: m16
    frame: start
    offset: [-0.000252, -0.000182, -0.01976]
    orientation: [1.0, -9.9e-05, -0.000348, 9.8e-05]
    gripper_command: 0.0
    rest: [-0.517551, 0.529943, -0.029487, -2.250874, 0.040778, 2.780758, 0.204467]
    duration: 0.88
    spread: 0.000873
    instances: 5
    spreads: {world: 0.019728, start: 0.000873, teabag: 0.002757, cup: 0.08579, kettle: 0.035528, hand: 0.03171}
    keeps: {teabag_hand_distance: 0.005411, cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds: {}
  aff15/m17:
    primitive: m17
    frame: start
    offset: [0.000711, 0.00315, 0.133085]
    orientation: [1.0, -0.000106, -0.000222, 0.000119]
    gripper_command: 0.0
    rest: [-0.450064, 0.232511, -0.088846, -2.290838, 0.029773, 2.497982, 0.221901]
    duration: 0.8
    spread: 0.006637
    instances: 10
    spreads: {world: 0.025212, start: 0.006637, cup: 0.034235, kettle: 0.073166, hand: 0.057661}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [0.000328, -9.0e-06, 0.007406]
  aff15/m27:
    primitive: m27
    frame: hand
    offset: [-0.002748, -0.000338, 0.067786]
    orientation: [1.0, -8.0e-06, 0.000265, -2.7e-05]
    gripper_command: 0.0
    rest: [0.084554, 0.558722, 0.02055, -1.420501, -0.012056, 1.982756, 0.892581]
    duration: 0.72
    spread: 0.000238
    instances: 3
    spreads: {world: 0.02319, start: 0.000596, kettle: 0.054718, hand: 0.000238}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [-0.000108, -0.000393, 0.001282]
  aff16/m18:
    primitive: m18
    frame: cup
    offset: [-0.001213, -0.002933, 0.111566]
    orientation: [1.0, -9.6e-05, -0.000146, 1.7e-05]
    gripper_command: 0.0
    rest: [-0.047047, 0.151789, 0.03532, -2.355621, -0.008682, 2.473519, 0.771533]
    duration: 0.7
    spread: 0.009047
    instances: 48
    spreads: {world: 0.040074, start: 0.047086, cup: 0.009047, kettle: 0.041921, hand: 0.067452}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [-0.000262, 0.0046, 0.007415]
  aff16/m27:
    primitive: m27
    frame: hand
    offset: [-0.002662, -0.000632, 0.068066]
    orientation: [1.0, -2.0e-05, 0.000209, -2.5e-05]
    gripper_command: 0.0
    rest: [0.094474, 0.567269, 0.024469, -1.474718, -0.014744, 2.042005, 0.907328]
    duration: 0.88
    spread: 0.000236
    instances: 3
    spreads: {world: 0.000236, start: 0.001326, kettle: 0.003116, hand: 0.000236}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000668, -0.012976, 0.001296]
  aff17/m20:
    primitive: m20
    frame: start
    offset: [3.0e-05, -2.3e-05, 0.000956]
    orientation: [1.0, -2.0e-06, -0.000168, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.02133, 0.183896, 0.004019, -2.364838, -0.001016, 2.544784, 0.76921]
    duration: 0.44
    spread: 0.000227
    instances: 50
    spreads: {world: 0.039729, start: 0.000227, cup: 0.00603, kettle: 0.038239, hand: 0.061269}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [7.0e-06, -0.010593, 0.007399]
  aff18/m13:
    primitive: m13
    frame: teabag
    offset: [0.011692, 0.005196, 0.113965]
    orientation: [1.0, -0.000103, -0.000189, 7.0e-05]
    gripper_command: 0.08
    rest: [-0.260595, 0.242291, -0.154046, -2.303776, 0.069525, 2.526834, 0.319679]
    duration: 1.38
    spread: 0.039956
    instances: 8
    spreads: {world: 0.054202, start: 0.053938, teabag: 0.039956, cup: 0.056065, kettle: 0.056599, hand: 0.072474}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff18/m14:
    primitive: m14
    frame: teabag
    offset: [-0.000551, -0.000325, 0.027541]
    orientation: [1.0, -8.9e-05, -0.000313, 8.2e-05]
    gripper_command: 0.08
    rest: [-0.413357, 0.484018, -0.090353, -2.247202, 0.101024, 2.733013, 0.18067]
    duration: 0.76
    spread: 0.002431
    instances: 6
    spreads: {world: 0.027531, start: 0.024728, teabag: 0.002431, cup: 0.03284, kettle: 0.035694, hand: 0.017293}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff18/m22:
    primitive: m22
    frame: cup
    offset: [0.000194, -5.5e-05, 0.001458]
    orientation: [1.0, -4.0e-06, -0.000229, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.01533, 0.390796, -0.005281, -2.344728, 0.00506, 2.735017, 0.760479]
    duration: 1.0
    spread: 0.000483
    instances: 18
    spreads: {world: 0.046747, start: 0.035316, teabag: 0.003831, cup: 0.000483, kettle: 0.002276, hand: 0.066695}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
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
    spreads: {world: 0.025608, start: 0.025508, teabag: 0.002385, cup: 0.036726, kettle: 0.063158, hand: 0.049041}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff19/m24:
    primitive: m24
    frame: start
    offset: [3.1e-05, 1.9e-05, -9.6e-05]
    orientation: [1.0, 1.3e-05, -0.000175, 1.3e-05]
    gripper_command: 0.0
    rest: [-0.01774, 0.384231, -0.003175, -2.358239, 0.002899, 2.741942, 0.762097]
    duration: 0.52
    spread: 0.000214
    instances: 35
    spreads: {world: 0.036174, start: 0.000214, kettle: 0.002159, hand: 0.063055}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff19/m25:
    primitive: m25
    frame: start
    offset: [-0.000155, 5.5e-05, 5.9e-05]
    orientation: [1.0, 3.0e-05, -0.000187, 1.6e-05]
    gripper_command: 0.0
    rest: [-0.016765, 0.350954, -0.003349, -2.419223, 0.003064, 2.769661, 0.762556]
    duration: 0.52
    spread: 0.000194
    instances: 3
    spreads: {world: 0.010874, start: 0.000194, kettle: 0.001379, hand: 0.056533}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff20/m25:
    primitive: m25
    frame: start
    offset: [0.000108, -1.6e-05, 0.003097]
    orientation: [1.0, 3.0e-06, -0.000243, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.016905, 0.377478, -0.003142, -2.358037, 0.002775, 2.736773, 0.76298]
    duration: 0.28
    spread: 0.000984
    instances: 29
    spreads: {world: 0.035565, start: 0.000984, kettle: 0.003128, hand: 0.058188}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000336, 3.0e-06, 0.001272]
  aff20/m32:
    primitive: m32
    frame: start
    offset: [0.000222, -9.0e-06, 0.001324]
    orientation: [1.0, -6.0e-06, -0.000242, 1.1e-05]
    gripper_command: 0.0
    rest: [-0.032752, 0.35087, -0.006658, -2.413196, 0.006213, 2.762125, 0.739984]
    duration: 0.18
    spread: 0.000703
    instances: 8
    spreads: {world: 0.031621, start: 0.000703, kettle: 0.002581, hand: 0.06621}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000281, -0.000324, 0.00121]
  aff20/m33:
    primitive: m33
    frame: start
    offset: [-2.3e-05, -8.5e-05, 0.003493]
    orientation: [1.0, 3.0e-06, -0.000184, -1.4e-05]
    gripper_command: 0.0
    rest: [0.056669, 0.447621, 0.009275, -2.233641, -0.007741, 2.680375, 0.858149]
    duration: 0.2
    spread: 0.0012
    instances: 7
    spreads: {world: 0.044368, start: 0.0012, kettle: 0.003336, hand: 0.070381}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [1.6e-05, 0.000884, 0.001261]
  aff21/m26:
    primitive: m26
    frame: hand
    offset: [-0.005789, -0.000218, 0.125874]
    orientation: [1.0, -1.3e-05, 0.000438, -5.0e-06]
    gripper_command: 0.0
    rest: [0.028862, 0.567534, 0.007658, -1.262784, -0.00452, 1.807903, 0.821136]
    duration: 1.32
    spread: 0.00167
    instances: 27
    spreads: {world: 0.062054, start: 0.090979, kettle: 0.092017, hand: 0.00167}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000252, -0.000135, 0.001253]
  aff22/m27:
    primitive: m27
    frame: hand
    offset: [-0.003126, -0.000213, 0.067712]
    orientation: [1.0, -1.2e-05, 0.000285, -2.0e-06]
    gripper_command: 0.0
    rest: [0.026666, 0.599981, 0.005495, -1.373621, -0.003471, 1.936691, 0.820193]
    duration: 0.76
    spread: 0.00073
    instances: 39
    spreads: {world: 0.049055, start: 0.001187, kettle: 0.061488, hand: 0.00073}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000231, -0.006284, 0.001236]
  aff22/m33:
    primitive: m33
    frame: start
    offset: [-0.000106, -3.1e-05, 0.016555]
    orientation: [1.0, -7.0e-06, -0.000189, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.012898, 0.434291, -0.002243, -2.189975, 0.001942, 2.630989, 0.768806]
    duration: 0.28
    spread: 0.00181
    instances: 5
    spreads: {world: 0.033869, start: 0.00181, kettle: 0.004201, hand: 0.056742}
    keeps: {teabag_cup_distance: 0.005411, cup_kettle_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000149, 0.000264, 0.001208]
  aff23/m28:
    primitive: m28
    frame: start
    offset: [-0.002864, -0.000123, -0.00015]
    orientation: [1.0, -1.4e-05, 0.000276, -1.0e-06]
    gripper_command: 0.08
    rest: [0.027128, 0.558519, 0.005355, -1.396436, -0.003323, 1.96838, 0.820178]
    duration: 0.48
    spread: 0.000516
    instances: 35
    spreads: {world: 0.048131, start: 0.000516, kettle: 0.051403, hand: 0.001161}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000267, -0.00463, 0.001226]
  aff24/m21:
    primitive: m21
    frame: start
    offset: [-0.024513, -0.018975, 0.051873]
    orientation: [1.0, -2.7e-05, -0.000133, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.018763, -0.067972, -0.01289, -2.456831, -0.001455, 2.426916, 0.755362]
    duration: 1.24
    spread: 0.031867
    instances: 5
    spreads: {world: 0.029725, start: 0.031867, teabag: 0.04199, cup: 0.034015, kettle: 0.034751, hand: 0.053273}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff24/m29:
    primitive: m29
    frame: start
    offset: [-0.000359, -3.8e-05, 0.039405]
    orientation: [1.0, -1.7e-05, 0.000345, -4.0e-06]
    gripper_command: 0.08
    rest: [0.029068, 0.527261, 0.007162, -1.336259, -0.003482, 1.881955, 0.820635]
    duration: 0.64
    spread: 0.000703
    instances: 47
    spreads: {world: 0.048057, start: 0.000703, teabag: 0.004545, cup: 0.001229, kettle: 0.06659, hand: 0.001353}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff24/m34:
    primitive: m34
    frame: hand
    offset: [-0.007532, -0.000769, 0.106639]
    orientation: [1.0, -1.8e-05, 0.000464, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028944, 0.605614, 0.005257, -1.211602, -0.00311, 1.818631, 0.819468]
    duration: 0.4
    spread: 0.000938
    instances: 6
    spreads: {world: 0.019967, start: 0.005433, teabag: 0.002977, cup: 0.000973, kettle: 0.017739, hand: 0.000938}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff25/m00:
    primitive: m00
    frame: kettle
    offset: [0.006489, 0.008649, 0.162946]
    orientation: [1.0, 0.000119, -7.3e-05, 2.6e-05]
    gripper_command: 0.08
    rest: [0.191293, -0.158198, 0.305528, -2.343707, 0.062701, 2.19512, 1.237414]
    duration: 1.08
    spread: 0.04634
    instances: 4
    spreads: {world: 0.025879, start: 0.025891, teabag: 0.056756, cup: 0.053712, kettle: 0.04634, hand: 0.043491}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff26/m02:
    primitive: m02
    frame: start
    offset: [-6.5e-05, 0.000146, -0.001924]
    orientation: [1.0, 0.000233, -0.000263, -6.1e-05]
    gripper_command: 0.0
    rest: [0.280773, 0.144823, 0.190886, -2.451973, -0.050944, 2.593204, 1.299491]
    duration: 0.52
    spread: 0.000362
    instances: 14
    spreads: {world: 0.021261, start: 0.000362, teabag: 0.160629, cup: 0.036374, kettle: 0.001394, hand: 0.037513}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff28/m00:
    primitive: m00
    frame: kettle
    offset: [0.014322, -0.044003, 0.148497]
    orientation: [1.0, 9.4e-05, -5.7e-05, 5.6e-05]
    gripper_command: 0.08
    rest: [0.164989, -0.056779, 0.22106, -2.253864, 0.01492, 2.21111, 1.168582]
    duration: 1.08
    spread: 0.048544
    instances: 7
    spreads: {world: 0.035419, start: 0.035523, teabag: 0.039622, cup: 0.079904, kettle: 0.048544, hand: 0.066831}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff29/m01:
    primitive: m01
    frame: kettle
    offset: [-0.000438, -0.001051, 0.013776]
    orientation: [1.0, 6.6e-05, -0.00025, -7.1e-05]
    gripper_command: 0.08
    rest: [0.26981, 0.151276, 0.211655, -2.440092, -0.059042, 2.586312, 1.284651]
    duration: 1.28
    spread: 0.003494
    instances: 8
    spreads: {world: 0.041197, start: 0.035653, teabag: 0.130475, cup: 0.044355, kettle: 0.003494, hand: 0.04151}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff29/m22:
    primitive: m22
    frame: cup
    offset: [0.000511, -2.1e-05, 0.000954]
    orientation: [1.0, 1.2e-05, -0.000249, -1.7e-05]
    gripper_command: 0.08
    rest: [0.054548, 0.356625, 0.009929, -2.411064, -0.009236, 2.767159, 0.858974]
    duration: 1.0
    spread: 0.000874
    instances: 3
    spreads: {world: 0.000737, start: 0.045368, teabag: 0.003651, cup: 0.000874, kettle: 0.001908, hand: 0.000842}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff30/m03:
    primitive: m03
    frame: start
    offset: [0.000737, -0.002781, 0.125056]
    orientation: [1.0, 0.00019, -0.000126, -1.9e-05]
    gripper_command: 0.0
    rest: [0.229442, -0.136779, 0.218426, -2.398951, 0.038614, 2.26483, 1.204322]
    duration: 1.04
    spread: 0.009636
    instances: 7
    spreads: {world: 0.019631, start: 0.009636, teabag: 0.108339, cup: 0.024273, hand: 0.024784}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000174, -0.001293, 0.011489]
  aff31/m06:
    primitive: m06
    frame: cup
    offset: [-0.002069, -0.015672, 0.198647]
    orientation: [-0.789629, 1.3e-05, 2.0e-06, 0.613585]
    gripper_command: 0.0
    rest: [-0.321091, 0.309272, -0.054817, -2.097483, 1.09764, 1.480703, -0.11586]
    duration: 2.06
    spread: 0.002346
    instances: 4
    spreads: {world: 0.044991, start: 0.003171, teabag: 0.049789, cup: 0.002346, hand: 0.039811}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-0.001363, 7.1e-05, 0.011643]
  aff33/m09:
    primitive: m09
    frame: cup
    offset: [-0.000167, 0.219461, 0.085315]
    orientation: [1.0, 0.000117, -0.000154, -0.000654]
    gripper_command: 0.0
    rest: [0.280886, 0.340169, 0.117891, -2.121721, -0.055324, 2.459233, 1.251019]
    duration: 1.3
    spread: 0.000413
    instances: 14
    spreads: {world: 0.043623, start: 0.005319, teabag: 0.003605, cup: 0.000413, hand: 0.056571}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [2.7e-05, -0.004556, 0.014936]
  aff33/m22:
    primitive: m22
    frame: cup
    offset: [-0.000175, -0.000115, 0.001259]
    orientation: [1.0, -2.0e-06, -0.000171, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.011597, 0.479802, -0.00236, -2.179863, 0.002319, 2.659392, 0.768455]
    duration: 0.84
    spread: 0.000273
    instances: 5
    spreads: {world: 0.025884, start: 0.032272, teabag: 0.00236, cup: 0.000273, kettle: 0.003097, hand: 0.054675}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff34/m15:
    primitive: m15
    frame: start
    offset: [-0.000122, -0.000301, -0.018614]
    orientation: [1.0, -8.0e-05, -0.000344, 9.3e-05]
    gripper_command: 0.08
    rest: [-0.411669, 0.525868, -0.0538, -2.254032, 0.076179, 2.777981, 0.255294]
    duration: 0.36
    spread: 0.000749
    instances: 13
    spreads: {world: 0.046057, start: 0.000749, teabag: 0.002803, cup: 0.036891, kettle: 0.063822, hand: 0.043263}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff35/m16:
    primitive: m16
    frame: start
    offset: [4.1e-05, -0.000103, -0.002305]
    orientation: [1.0, -8.6e-05, -0.000333, 9.2e-05]
    gripper_command: 0.0
    rest: [-0.503001, 0.535592, -0.040512, -2.242434, 0.05623, 2.775976, 0.193631]
    duration: 0.56
    spread: 0.000835
    instances: 23
    spreads: {world: 0.016669, start: 0.000835, cup: 0.066046, kettle: 0.040308, hand: 0.048808}
    keeps: {teabag_hand_distance: 0.005411, cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds: {}
  aff36/m17:
    primitive: m17
    frame: start
    offset: [0.000752, 0.004002, 0.138823]
    orientation: [1.0, -0.000141, -0.000204, 0.000113]
    gripper_command: 0.0
    rest: [-0.438589, 0.233055, -0.082308, -2.254473, 0.030353, 2.483917, 0.226154]
    duration: 0.76
    spread: 0.005659
    instances: 19
    spreads: {world: 0.041181, start: 0.005659, cup: 0.059506, kettle: 0.092348, hand: 0.068033}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [0.000165, 2.7e-05, 0.007391]
  aff38/m26:
    primitive: m26
    frame: hand
    offset: [-0.004516, -0.000255, 0.126361]
    orientation: [1.0, -1.2e-05, 0.000316, -7.0e-06]
    gripper_command: 0.0
    rest: [0.024033, 0.510969, 0.007667, -1.372952, -0.004254, 1.887827, 0.821181]
    duration: 1.44
    spread: 0.000973
    instances: 18
    spreads: {world: 0.038607, start: 0.045092, kettle: 0.047215, hand: 0.000973}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000357, -0.000212, 0.00126]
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
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff40/m01:
    primitive: m01
    frame: kettle
    offset: [0.000283, -0.000135, 0.014255]
    orientation: [1.0, 6.8e-05, -0.000247, -7.0e-05]
    gripper_command: 0.08
    rest: [0.270724, 0.147429, 0.203969, -2.441525, -0.059192, 2.58349, 1.291842]
    duration: 1.24
    spread: 0.002299
    instances: 23
    spreads: {world: 0.025771, start: 0.038025, teabag: 0.160366, cup: 0.066893, kettle: 0.002299, hand: 0.052038}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff42/m24:
    primitive: m24
    frame: start
    offset: [2.7e-05, -1.1e-05, 1.8e-05]
    orientation: [1.0, 1.3e-05, -0.000191, -1.3e-05]
    gripper_command: 0.0
    rest: [0.039332, 0.45094, 0.004911, -2.233273, -0.004805, 2.683827, 0.833267]
    duration: 0.44
    spread: 0.000293
    instances: 7
    spreads: {world: 0.037608, start: 0.000293, kettle: 0.002374, hand: 0.063921}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff43/m17:
    primitive: m17
    frame: start
    offset: [0.001437, 0.006121, 0.119887]
    orientation: [1.0, -0.000133, -0.000239, 0.000123]
    gripper_command: 0.0
    rest: [-0.467871, 0.256785, -0.079443, -2.278948, 0.035026, 2.520866, 0.207589]
    duration: 0.76
    spread: 0.006885
    instances: 20
    spreads: {world: 0.017118, start: 0.006885, cup: 0.040528, kettle: 0.041752, hand: 0.055374}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [-0.000597, -0.000224, 0.007419]
  aff44/m03:
    primitive: m03
    frame: start
    offset: [0.000843, -0.00168, 0.137521]
    orientation: [1.0, 0.000203, -0.000107, -7.2e-05]
    gripper_command: 0.0
    rest: [0.297992, -0.002074, 0.216148, -2.210574, 0.00142, 2.217231, 1.308753]
    duration: 1.16
    spread: 0.006433
    instances: 12
    spreads: {world: 0.053543, start: 0.006433, teabag: 0.164201, cup: 0.058217, hand: 0.0645}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.001186, 8.6e-05, 0.011465]
  aff44/m21:
    primitive: m21
    frame: start
    offset: [-0.003051, 0.004186, 0.033421]
    orientation: [1.0, -3.4e-05, -0.000118, -1.2e-05]
    gripper_command: 0.08
    rest: [0.063738, 0.179849, 0.040827, -2.250696, -0.010852, 2.436448, 0.897475]
    duration: 0.68
    spread: 0.001438
    instances: 3
    spreads: {world: 0.00785, start: 0.001438, teabag: 0.00959, cup: 0.002844, kettle: 0.00785, hand: 0.010183}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff45/m00:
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
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff45/m21:
    primitive: m21
    frame: start
    offset: [-0.020189, 0.073428, 0.046093]
    orientation: [1.0, -8.4e-05, -0.000109, -0.000124]
    gripper_command: 0.08
    rest: [0.040965, 0.169936, 0.034878, -2.205587, -0.008294, 2.375078, 0.866125]
    duration: 0.92
    spread: 0.023554
    instances: 3
    spreads: {world: 0.025672, start: 0.023554, teabag: 0.030245, cup: 0.02556, kettle: 0.025672, hand: 0.025672}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff45/m31:
    primitive: m31
    frame: kettle
    offset: [0.001403, -0.002829, 0.141678]
    orientation: [1.0, 0.000144, -0.000114, -4.8e-05]
    gripper_command: 0.08
    rest: [0.240076, -0.056547, 0.249189, -2.345691, 0.017333, 2.244776, 1.272806]
    duration: 0.88
    spread: 0.047691
    instances: 25
    spreads: {world: 0.062797, start: 0.057276, teabag: 0.081036, cup: 0.06002, kettle: 0.047691, hand: 0.074287}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff46/m06:
    primitive: m06
    frame: start
    offset: [-2.7e-05, -0.125286, 0.07254]
    orientation: [-0.792648, 2.8e-05, 1.0e-06, 0.609679]
    gripper_command: 0.0
    rest: [-0.35612, 0.340668, 0.073709, -2.061528, 1.139133, 1.520202, -0.079782]
    duration: 2.26
    spread: 0.002081
    instances: 10
    spreads: {world: 0.049742, start: 0.002081, teabag: 0.008083, cup: 0.005226, hand: 0.060866}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000139, 0.006868, 0.011955]
  aff47/m06:
    primitive: m06
    frame: start
    offset: [3.1e-05, -0.127612, 0.072813]
    orientation: [-0.78641, -1.5e-05, 1.0e-05, 0.617705]
    gripper_command: 0.0
    rest: [-0.361028, 0.345914, -0.115071, -2.048068, 1.086631, 1.420104, -0.141267]
    duration: 2.4
    spread: 0.002391
    instances: 3
    spreads: {world: 0.003121, start: 0.002391, teabag: 0.003214, cup: 0.003113, hand: 0.003121}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-0.000724, 0.00541, 0.011724]
  aff47/m07:
    primitive: m07
    frame: start
    offset: [-0.000647, 0.000454, 0.012267]
    orientation: [-0.78874, 0.00014, 0.000143, 0.614727]
    gripper_command: 0.0
    rest: [-0.418806, 0.335005, -0.023281, -2.028411, 1.070397, 1.429606, -0.108201]
    duration: 1.2
    spread: 0.000586
    instances: 3
    spreads: {world: 0.016296, start: 0.000586, teabag: 0.018511, cup: 0.006989, hand: 0.086198}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds:
      kettle: [0.002425, -0.008968, 0.012597]
  aff48/m12:
    primitive: m12
    frame: cup
    offset: [-0.000363, 0.219364, 0.134218]
    orientation: [1.0, 5.6e-05, -8.0e-05, -7.2e-05]
    gripper_command: 0.08
    rest: [0.294428, 0.303534, 0.112945, -2.025055, -0.037889, 2.325969, 1.224017]
    duration: 0.44
    spread: 0.000792
    instances: 31
    spreads: {world: 0.051457, start: 0.002235, teabag: 0.072673, cup: 0.000792, kettle: 0.002253, hand: 0.063642}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff48/m21:
    primitive: m21
    frame: start
    offset: [-1.7e-05, -0.000187, 0.029926]
    orientation: [1.0, 1.0e-06, -0.000154, -5.0e-06]
    gripper_command: 0.08
    rest: [0.021645, 0.128432, 0.02194, -2.354426, -0.003698, 2.472276, 0.834457]
    duration: 0.6
    spread: 0.000715
    instances: 10
    spreads: {world: 0.043082, start: 0.000715, teabag: 0.011406, cup: 0.006615, kettle: 0.054405, hand: 0.076178}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff49/m16:
    primitive: m16
    frame: teabag
    offset: [0.001765, -9.0e-06, 0.007488]
    orientation: [1.0, -0.000103, -0.00033, 9.5e-05]
    gripper_command: 0.0
    rest: [-0.498821, 0.544437, -0.040561, -2.222616, 0.056178, 2.765512, 0.202822]
    duration: 0.54
    spread: 0.001037
    instances: 4
    spreads: {world: 0.022338, start: 0.000937, teabag: 0.001037, cup: 0.051349, kettle: 0.095947, hand: 0.040149}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff50/m19:
    primitive: m19
    frame: start
    offset: [0.000666, 0.003996, -0.029578]
    orientation: [1.0, -0.000127, -0.000133, 3.0e-05]
    gripper_command: 0.0
    rest: [-0.008592, 0.25004, 0.036356, -2.245652, -0.012468, 2.494284, 0.831435]
    duration: 0.52
    spread: 0.00172
    instances: 27
    spreads: {world: 0.050974, start: 0.00172, cup: 0.006643, kettle: 0.023701, hand: 0.065534}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [0.000339, -0.01255, 0.007392]
  aff53/m03:
    primitive: m03
    frame: start
    offset: [0.000413, -0.000893, 0.118762]
    orientation: [1.0, 0.000217, -0.000122, -3.4e-05]
    gripper_command: 0.0
    rest: [0.260582, -0.095484, 0.222433, -2.374548, 0.030157, 2.268427, 1.244833]
    duration: 1.06
    spread: 0.006325
    instances: 14
    spreads: {world: 0.023752, start: 0.006325, teabag: 0.120639, cup: 0.051578, hand: 0.040506}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-8.6e-05, 0.000553, 0.011979]
  aff54/m16:
    primitive: m16
    frame: teabag
    offset: [-0.000493, -0.000539, 0.007442]
    orientation: [1.0, -9.9e-05, -0.000358, 0.00011]
    gripper_command: 0.0
    rest: [-0.537807, 0.526315, -0.033376, -2.260957, 0.046559, 2.786189, 0.175267]
    duration: 0.76
    spread: 0.000543
    instances: 3
    spreads: {world: 0.006803, start: 0.000586, teabag: 0.000543, cup: 0.032241, kettle: 0.032101, hand: 0.033516}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff55/m02:
    primitive: m02
    frame: kettle
    offset: [-0.000511, 0.000956, 0.011499]
    orientation: [1.0, 0.000107, -0.000247, -7.9e-05]
    gripper_command: 0.0
    rest: [0.325639, 0.147532, 0.207851, -2.448971, -0.061852, 2.591858, 1.369984]
    duration: 0.66
    spread: 0.000827
    instances: 4
    spreads: {world: 0.034794, start: 0.00275, teabag: 0.090074, cup: 0.043539, kettle: 0.000827, hand: 0.043991}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff56/m11:
    primitive: m11
    frame: cup
    offset: [-0.000144, 0.219314, 0.077119]
    orientation: [1.0, 5.3e-05, -0.000174, -6.5e-05]
    gripper_command: 0.08
    rest: [0.256077, 0.282075, 0.11022, -2.242114, -0.054643, 2.521426, 1.21105]
    duration: 0.44
    spread: 0.000352
    instances: 5
    spreads: {world: 0.020231, start: 0.000341, teabag: 0.073189, cup: 0.000352, hand: 0.061192}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-0.000137, 0.009865, 0.012125]
  aff57/m05:
    primitive: m05
    frame: cup
    offset: [0.000659, 0.111353, 0.12621]
    orientation: [1.0, 9.4e-05, -2.7e-05, -0.000707]
    gripper_command: 0.0
    rest: [0.103759, 0.247031, 0.066873, -2.134084, -0.017479, 2.380711, 0.964844]
    duration: 0.62
    spread: 0.003228
    instances: 6
    spreads: {world: 0.030117, start: 0.007669, teabag: 0.041034, cup: 0.003228, hand: 0.065197}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.001388, 0.009772, 0.011452]
  aff57/m09:
    primitive: m09
    frame: cup
    offset: [-0.000495, 0.219424, 0.089416]
    orientation: [0.999981, 9.8e-05, -0.000106, -0.006214]
    gripper_command: 0.0
    rest: [0.32049, 0.420859, 0.091265, -1.980097, -0.03855, 2.403368, 1.217362]
    duration: 1.08
    spread: 4.6e-05
    instances: 3
    spreads: {world: 0.000138, start: 0.006691, teabag: 0.001701, cup: 4.6e-05, hand: 0.000138}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.00157, -0.004456, 0.014597]
  aff58/m15:
    primitive: m15
    frame: start
    offset: [0.000107, -0.000136, -0.017903]
    orientation: [1.0, -9.9e-05, -0.000368, 9.6e-05]
    gripper_command: 0.08
    rest: [-0.488404, 0.52768, -0.070738, -2.250589, 0.097208, 2.773476, 0.140776]
    duration: 0.42
    spread: 0.00072
    instances: 6
    spreads: {world: 0.004681, start: 0.00072, teabag: 0.001525, cup: 0.020552, kettle: 0.017954, hand: 0.00825}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff63/m03:
    primitive: m03
    frame: start
    offset: [0.002386, -0.002524, 0.128062]
    orientation: [1.0, 0.0002, -0.000115, -7.3e-05]
    gripper_command: 0.0
    rest: [0.322211, 0.028658, 0.216026, -2.176964, -0.007191, 2.255104, 1.327184]
    duration: 1.12
    spread: 0.015022
    instances: 3
    spreads: {world: 0.018512, start: 0.015022, teabag: 0.150959, cup: 0.018512, hand: 0.019301}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [-0.001042, -0.000431, 0.011765]
  aff64/m21:
    primitive: m21
    frame: start
    offset: [-0.001109, 0.031789, 0.041292]
    orientation: [1.0, -3.3e-05, -0.000115, -2.1e-05]
    gripper_command: 0.08
    rest: [0.010041, 0.144068, 0.018516, -2.327851, -0.001359, 2.397105, 0.814702]
    duration: 1.04
    spread: 0.028738
    instances: 11
    spreads: {world: 0.037886, start: 0.028738, teabag: 0.042578, cup: 0.029433, kettle: 0.049582, hand: 0.05319}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff65/m06:
    primitive: m06
    frame: start
    offset: [6.2e-05, -0.130766, 0.07192]
    orientation: [-0.778344, 3.0e-06, 5.0e-06, 0.627838]
    gripper_command: 0.0
    rest: [-0.427693, 0.418274, -0.020214, -1.959546, 1.092051, 1.471931, -0.096738]
    duration: 2.12
    spread: 0.001222
    instances: 4
    spreads: {world: 0.035139, start: 0.001222, teabag: 0.037805, cup: 0.005702, hand: 0.047705}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000675, 0.008336, 0.011699]
  aff65/m07:
    primitive: m07
    frame: start
    offset: [-0.00118, 0.000408, 0.022457]
    orientation: [-0.79647, 0.00013, 0.000128, 0.604678]
    gripper_command: 0.0
    rest: [-0.474658, 0.401188, 0.084906, -1.904215, 1.056162, 1.468076, -0.010391]
    duration: 1.24
    spread: 0.002753
    instances: 4
    spreads: {world: 0.025592, start: 0.002753, teabag: 0.146794, cup: 0.005935, hand: 0.047272}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000805, -0.009321, 0.012725]
  aff66/m11:
    primitive: m11
    frame: cup
    offset: [2.8e-05, 0.219551, 0.085472]
    orientation: [1.0, 5.4e-05, -0.000166, -6.7e-05]
    gripper_command: 0.08
    rest: [0.281058, 0.268274, 0.12263, -2.239704, -0.052611, 2.502011, 1.208077]
    duration: 0.46
    spread: 0.000863
    instances: 10
    spreads: {world: 0.035142, start: 0.000895, teabag: 0.035597, cup: 0.000863, hand: 0.05447}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000655, 0.009759, 0.011566]
  aff67/m06:
    primitive: m06
    frame: start
    offset: [8.5e-05, -0.127218, 0.072057]
    orientation: [-0.787131, 2.1e-05, -3.0e-06, 0.616785]
    gripper_command: 0.0
    rest: [-0.403029, 0.381434, -0.012947, -1.976851, 1.078903, 1.471311, -0.084507]
    duration: 2.26
    spread: 0.002701
    instances: 8
    spreads: {world: 0.030775, start: 0.002701, teabag: 0.055873, cup: 0.005324, hand: 0.05792}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.001155, 0.006077, 0.011455]
  aff68/m09:
    primitive: m09
    frame: cup
    offset: [-0.000158, 0.219553, 0.088331]
    orientation: [0.999989, 9.7e-05, -0.00018, -0.004603]
    gripper_command: 0.0
    rest: [0.229251, 0.257188, 0.124912, -2.243626, -0.039897, 2.501085, 1.165892]
    duration: 1.24
    spread: 0.000404
    instances: 7
    spreads: {world: 0.000971, start: 0.005176, teabag: 0.000974, cup: 0.000404, hand: 0.001336}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.000325, -0.004157, 0.014613]
  aff70/m19:
    primitive: m19
    frame: start
    offset: [4.7e-05, -9.1e-05, -0.020135]
    orientation: [1.0, -0.000105, -0.000177, 2.8e-05]
    gripper_command: 0.0
    rest: [-0.046096, 0.191533, 0.010855, -2.381884, -0.003982, 2.554638, 0.753594]
    duration: 0.44
    spread: 0.00519
    instances: 7
    spreads: {world: 0.041254, start: 0.00519, cup: 0.006603, kettle: 0.076677, hand: 0.040644}
    keeps: {cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      teabag: [0.000298, -0.012709, 0.007317]
  aff71/m21:
    primitive: m21
    frame: start
    offset: [-0.015693, 0.029405, 0.046428]
    orientation: [1.0, -5.4e-05, -0.000104, -4.6e-05]
    gripper_command: 0.08
    rest: [0.017222, 0.145176, 0.020067, -2.228759, -0.003109, 2.4034, 0.821139]
    duration: 0.92
    spread: 0.007716
    instances: 5
    spreads: {world: 0.052533, start: 0.007716, teabag: 0.020212, cup: 0.014998, kettle: 0.038657, hand: 0.054169}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff72/m06:
    primitive: m06
    frame: start
    offset: [-6.0e-06, -0.127801, 0.072192]
    orientation: [-0.785611, 9.0e-06, 2.0e-06, 0.618721]
    gripper_command: 0.0
    rest: [-0.422231, 0.396836, 0.077409, -1.955658, 1.093698, 1.453459, -0.055483]
    duration: 2.2
    spread: 0.001123
    instances: 7
    spreads: {world: 0.045052, start: 0.001123, teabag: 0.003692, cup: 0.004518, hand: 0.057823}
    keeps: {teabag_cup_distance: 0.005411, teabag_hand_distance: 0.005411, cup_hand_distance: 0.005411}
    holds:
      kettle: [0.001501, 0.002378, 0.011493]
  aff75/m28:
    primitive: m28
    frame: start
    offset: [-0.002847, -0.000249, -0.00022]
    orientation: [1.0, -1.8e-05, 0.000271, -2.0e-06]
    gripper_command: 0.08
    rest: [0.029305, 0.588241, 0.007167, -1.401517, -0.003702, 1.944681, 0.820676]
    duration: 0.48
    spread: 0.000687
    instances: 7
    spreads: {world: 0.047462, start: 0.000687, kettle: 0.064924, hand: 0.00137}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [-9.8e-05, 0.00977, 0.001284]
  aff76/m15:
    primitive: m15
    frame: start
    offset: [0.000162, 0.000286, -0.013885]
    orientation: [1.0, -9.7e-05, -0.00033, 9.8e-05]
    gripper_command: 0.08
    rest: [-0.475474, 0.540783, -0.069118, -2.211419, 0.089046, 2.743585, 0.170048]
    duration: 0.36
    spread: 0.003278
    instances: 11
    spreads: {world: 0.017363, start: 0.003278, teabag: 0.004356, cup: 0.035719, kettle: 0.058673, hand: 0.053127}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff78/m16:
    primitive: m16
    frame: teabag
    offset: [0.001, 0.000245, 0.007486]
    orientation: [1.0, -9.4e-05, -0.000288, 0.000105]
    gripper_command: 0.0
    rest: [-0.518751, 0.553654, -0.036353, -2.205369, 0.049072, 2.757776, 0.188383]
    duration: 0.8
    spread: 0.001779
    instances: 5
    spreads: {world: 0.03586, start: 0.002116, teabag: 0.001779, cup: 0.038876, kettle: 0.082995, hand: 0.02143}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff84/m02:
    primitive: m02
    frame: start
    offset: [8.6e-05, 6.0e-05, -0.002695]
    orientation: [1.0, 4.2e-05, -0.000228, -6.9e-05]
    gripper_command: 0.0
    rest: [0.307312, 0.24688, 0.154233, -2.298339, -0.064915, 2.541365, 1.284598]
    duration: 0.52
    spread: 0.0017
    instances: 9
    spreads: {world: 0.034203, start: 0.0017, teabag: 0.064965, cup: 0.040836, hand: 0.051628}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
  aff85/m26:
    primitive: m26
    frame: hand
    offset: [-0.004545, -0.000271, 0.125829]
    orientation: [1.0, -1.4e-05, 0.000381, -1.1e-05]
    gripper_command: 0.0
    rest: [0.028888, 0.561116, 0.008268, -1.29484, -0.00432, 1.856392, 0.82116]
    duration: 1.2
    spread: 0.001926
    instances: 3
    spreads: {world: 0.028629, start: 0.067612, kettle: 0.067709, hand: 0.001926}
    keeps: {teabag_cup_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds:
      cup: [2.0e-06, 0.00377, 0.00136]
  aff94/m28:
    primitive: m28
    frame: start
    offset: [-0.003873, -0.000644, -0.000602]
    orientation: [1.0, -1.0e-06, 0.000416, -5.9e-05]
    gripper_command: 0.08
    rest: [0.114431, 0.614584, 0.022919, -1.246392, -0.013781, 1.861647, 0.922515]
    duration: 0.48
    spread: 6.1e-05
    instances: 3
    spreads: {world: 0.000223, start: 6.1e-05, kettle: 0.003161, hand: 0.000223}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, cup_kettle_distance: 0.005411,
      kettle_hand_distance: 0.005411}
    holds:
      cup: [0.000243, -0.011292, 0.001348]
  aff96/m16:
    primitive: m16
    frame: start
    offset: [1.0e-06, -0.000174, -0.020017]
    orientation: [1.0, -7.8e-05, -0.000286, 8.8e-05]
    gripper_command: 0.0
    rest: [-0.396461, 0.545662, -0.021713, -2.220366, 0.03006, 2.765331, 0.340725]
    duration: 1.14
    spread: 0.000932
    instances: 4
    spreads: {world: 0.003502, start: 0.000932, teabag: 0.002411, cup: 0.003502, kettle: 0.018008, hand: 0.003502}
    keeps: {teabag_cup_distance: 0.005411, teabag_kettle_distance: 0.005411, teabag_hand_distance: 0.005411,
      cup_kettle_distance: 0.005411, cup_hand_distance: 0.005411, kettle_hand_distance: 0.005411}
    holds: {}
