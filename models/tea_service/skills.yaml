format: skilligent.skills/1
skills:
  m00:
    primitive: m00
    frame: teabag
    offset: [0.001016, 0.0003, 0.027482]
    orientation: [1.0, -9.5e-05, -0.000322, 7.9e-05]
    gripper_command: 0.08
    rest: [-0.436952, 0.490051, -0.0969, -2.245058, 0.112882, 2.730482, 0.149513]
    duration: 1.78
    spread: 0.002626
    instances: 50
    spreads: {world: 0.025761, start: 0.025763, teabag: 0.002626, cup: 0.048879, kettle: 0.0707, hand: 0.056339}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m01:
    primitive: m01
    frame: start
    offset: [-8.9e-05, -9.9e-05, -0.017869]
    orientation: [1.0, -9.5e-05, -0.000339, 9.5e-05]
    gripper_command: 0.08
    rest: [-0.471227, 0.537472, -0.06509, -2.232541, 0.087529, 2.767064, 0.170198]
    duration: 0.4
    spread: 0.000755
    instances: 50
    spreads: {world: 0.025763, start: 0.000755, teabag: 0.002608, cup: 0.048947, kettle: 0.070766, hand: 0.056354}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m02:
    primitive: m02
    frame: start
    offset: [-4.6e-05, -8.3e-05, -0.001956]
    orientation: [1.0, -9.8e-05, -0.00032, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.500129, 0.540051, -0.039294, -2.231985, 0.053154, 2.769559, 0.193947]
    duration: 0.56
    spread: 0.00082
    instances: 50
    spreads: {world: 0.025844, start: 0.00082, cup: 0.048827, kettle: 0.070535, hand: 0.057289}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m03:
    primitive: m03
    frame: start
    offset: [0.001161, 0.006528, 0.133062]
    orientation: [1.0, -0.000126, -0.000216, 0.000103]
    gripper_command: 0.0
    rest: [-0.428925, 0.227394, -0.08263, -2.27732, 0.031519, 2.497637, 0.239897]
    duration: 0.8
    spread: 0.009377
    instances: 50
    spreads: {world: 0.037942, start: 0.009377, cup: 0.070124, kettle: 0.05481, hand: 0.068425}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m04:
    primitive: m04
    frame: cup
    offset: [0.000451, -0.000131, 0.085108]
    orientation: [1.0, -0.000118, -0.000165, 2.5e-05]
    gripper_command: 0.0
    rest: [-0.031636, 0.17596, 0.017514, -2.360576, -0.005709, 2.54154, 0.769275]
    duration: 1.08
    spread: 0.006439
    instances: 50
    spreads: {world: 0.042471, start: 0.072086, cup: 0.006439, kettle: 0.050578, hand: 0.060583}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m05:
    primitive: m05
    frame: start
    offset: [3.3e-05, 1.9e-05, 0.000942]
    orientation: [1.0, -5.0e-06, -0.000164, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.023124, 0.174105, 0.004885, -2.360198, -0.002038, 2.539353, 0.766569]
    duration: 0.48
    spread: 0.000282
    instances: 50
    spreads: {world: 0.042606, start: 0.000282, cup: 0.006234, kettle: 0.050987, hand: 0.0609}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m06:
    primitive: m06
    frame: start
    offset: [-0.000285, 0.000237, 0.030195]
    orientation: [1.0, -1.2e-05, -0.000145, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.015278, 0.107896, -0.000103, -2.350676, -6.0e-05, 2.461988, 0.770052]
    duration: 0.52
    spread: 0.000717
    instances: 50
    spreads: {world: 0.040449, start: 0.000717, teabag: 0.009631, cup: 0.006847, kettle: 0.049504, hand: 0.060193}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m07:
    primitive: m07
    frame: kettle
    offset: [0.000708, -0.001384, 0.134581]
    orientation: [1.0, 0.000166, -0.000113, -4.6e-05]
    gripper_command: 0.08
    rest: [0.228505, -0.083501, 0.246359, -2.354414, 0.030218, 2.252522, 1.248106]
    duration: 1.04
    spread: 0.015926
    instances: 50
    spreads: {world: 0.034848, start: 0.046355, teabag: 0.069433, cup: 0.047993, kettle: 0.015926, hand: 0.050171}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m08:
    primitive: m08
    frame: kettle
    offset: [0.000157, -0.000593, 0.014206]
    orientation: [1.0, 6.9e-05, -0.000247, -7.3e-05]
    gripper_command: 0.08
    rest: [0.284038, 0.144416, 0.20447, -2.443728, -0.060133, 2.584134, 1.297212]
    duration: 1.2
    spread: 0.002722
    instances: 50
    spreads: {world: 0.032505, start: 0.016684, teabag: 0.076815, cup: 0.051968, kettle: 0.002722, hand: 0.04226}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m09:
    primitive: m09
    frame: start
    offset: [-4.5e-05, 6.5e-05, -0.00192]
    orientation: [1.0, 0.000161, -0.000256, -6.7e-05]
    gripper_command: 0.0
    rest: [0.300057, 0.149925, 0.189291, -2.444361, -0.058337, 2.59046, 1.294282]
    duration: 0.52
    spread: 0.000512
    instances: 50
    spreads: {world: 0.032243, start: 0.000512, teabag: 0.076825, cup: 0.051858, hand: 0.042337}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m10:
    primitive: m10
    frame: start
    offset: [0.001122, -0.002137, 0.126782]
    orientation: [1.0, 0.000222, -0.000125, -3.6e-05]
    gripper_command: 0.0
    rest: [0.269864, -0.086934, 0.219555, -2.355935, 0.027454, 2.251956, 1.241477]
    duration: 1.08
    spread: 0.011242
    instances: 50
    spreads: {world: 0.036266, start: 0.011242, teabag: 0.073103, cup: 0.05274, hand: 0.046924}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  m11:
    primitive: m11
    frame: cup
    offset: [-8.3e-05, 0.109639, 0.128301]
    orientation: [1.0, 0.000141, -0.000123, -4.8e-05]
    gripper_command: 0.0
    rest: [0.105106, 0.105085, 0.086088, -2.321223, -0.012994, 2.422366, 0.986379]
    duration: 1.02
    spread: 0.005655
    instances: 50
    spreads: {world: 0.040337, start: 0.051559, teabag: 0.010975, cup: 0.005655, hand: 0.06469}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  m12:
    primitive: m12
    frame: start
    offset: [6.0e-06, 4.7e-05, -0.001972]
    orientation: [0.999999, 8.7e-05, -2.6e-05, -0.001019]
    gripper_command: 0.0
    rest: [0.107726, 0.112822, 0.085211, -2.325707, -0.010342, 2.438218, 0.984611]
    duration: 0.48
    spread: 0.003005
    instances: 50
    spreads: {world: 0.040156, start: 0.003005, teabag: 0.0076, cup: 0.004092, hand: 0.058632}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m13:
    primitive: m13
    frame: start
    offset: [-1.3e-05, -0.124643, 0.072388]
    orientation: [-0.7936, 8.0e-06, 1.6e-05, 0.608439]
    gripper_command: 0.0
    rest: [-0.354119, 0.332967, -0.101634, -2.059321, 1.090159, 1.488798, -0.128271]
    duration: 2.28
    spread: 0.002812
    instances: 50
    spreads: {world: 0.039813, start: 0.002812, teabag: 0.007826, cup: 0.005206, hand: 0.058293}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  m14:
    primitive: m14
    frame: start
    offset: [-0.00062, 6.2e-05, 0.002228]
    orientation: [-0.795617, 0.0001, 0.000135, 0.6058]
    gripper_command: 0.0
    rest: [-0.403551, 0.331731, -0.029991, -2.061678, 1.076257, 1.497652, -0.120351]
    duration: 0.92
    spread: 0.001241
    instances: 50
    spreads: {world: 0.03948, start: 0.001241, teabag: 0.010436, cup: 0.006265, hand: 0.061453}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m15:
    primitive: m15
    frame: start
    offset: [-9.1e-05, 0.00207, 0.097342]
    orientation: [0.878827, -0.000188, -0.000371, -0.47714]
    gripper_command: 0.0
    rest: [-0.308906, 0.059038, -0.060813, -2.041714, 0.905609, 1.61356, 0.160113]
    duration: 0.7
    spread: 0.001611
    instances: 50
    spreads: {world: 0.034807, start: 0.001611, teabag: 0.008836, cup: 0.005872, hand: 0.064569}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  m16:
    primitive: m16
    frame: cup
    offset: [-0.000111, 0.219522, 0.098641]
    orientation: [0.999835, 7.7e-05, -0.000204, -0.018153]
    gripper_command: 0.0
    rest: [0.232023, 0.249397, 0.143141, -2.235284, -0.001215, 2.488207, 1.180232]
    duration: 1.08
    spread: 0.007324
    instances: 50
    spreads: {world: 0.041592, start: 0.010043, teabag: 0.013716, cup: 0.007324, hand: 0.062668}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  m17:
    primitive: m17
    frame: cup
    offset: [-6.2e-05, 0.219464, 0.085565]
    orientation: [1.0, 0.000111, -0.000173, -0.00089]
    gripper_command: 0.0
    rest: [0.264976, 0.270791, 0.127991, -2.228358, -0.053297, 2.4967, 1.216]
    duration: 0.2
    spread: 0.000627
    instances: 50
    spreads: {world: 0.041205, start: 0.006417, teabag: 0.004067, cup: 0.000627, hand: 0.06037}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m18:
    primitive: m18
    frame: cup
    offset: [-5.0e-05, 0.219483, 0.080062]
    orientation: [1.0, 5.1e-05, -0.000171, -6.5e-05]
    gripper_command: 0.08
    rest: [0.274386, 0.282229, 0.114629, -2.227253, -0.054103, 2.502733, 1.219965]
    duration: 0.52
    spread: 0.00238
    instances: 50
    spreads: {world: 0.041654, start: 0.002695, teabag: 0.005184, cup: 0.00238, hand: 0.060217}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m19:
    primitive: m19
    frame: cup
    offset: [-0.000162, 0.219388, 0.133868]
    orientation: [1.0, 5.4e-05, -0.000126, -7.0e-05]
    gripper_command: 0.08
    rest: [0.265137, 0.181563, 0.125563, -2.209941, -0.035542, 2.385411, 1.201185]
    duration: 0.4
    spread: 0.000903
    instances: 50
    spreads: {world: 0.04003, start: 0.002548, teabag: 0.004424, cup: 0.000903, kettle: 0.003, hand: 0.059623}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m20:
    primitive: m20
    frame: cup
    offset: [-7.6e-05, 0.002716, 0.128398]
    orientation: [1.0, -9.7e-05, -0.000129, 4.0e-06]
    gripper_command: 0.08
    rest: [0.00532, 0.091936, -0.016644, -2.348951, 0.001479, 2.430072, 0.770271]
    duration: 1.12
    spread: 0.011282
    instances: 50
    spreads: {world: 0.038921, start: 0.01205, teabag: 0.017163, cup: 0.011282, kettle: 0.012935, hand: 0.059954}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m21:
    primitive: m21
    frame: cup
    offset: [0.000159, -1.2e-05, 0.001476]
    orientation: [1.0, -1.0e-06, -0.000226, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.010366, 0.386306, -0.006888, -2.351385, 0.006783, 2.738104, 0.762472]
    duration: 0.76
    spread: 0.000457
    instances: 50
    spreads: {world: 0.041338, start: 0.011857, teabag: 0.003235, cup: 0.000457, kettle: 0.002819, hand: 0.060396}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m22:
    primitive: m22
    frame: cup
    offset: [0.000203, 2.6e-05, 0.001339]
    orientation: [1.0, -2.0e-06, -0.000229, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.01301, 0.387341, -0.004272, -2.351834, 0.004105, 2.738648, 0.764426]
    duration: 0.52
    spread: 0.000288
    instances: 50
    spreads: {world: 0.041313, start: 0.000417, teabag: 0.00323, cup: 0.000288, kettle: 0.002592, hand: 0.060134}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m23:
    primitive: m23
    frame: start
    offset: [5.2e-05, -2.7e-05, -9.0e-05]
    orientation: [1.0, 2.0e-06, -0.000197, 8.0e-06]
    gripper_command: 0.0
    rest: [-0.013825, 0.387792, -0.003375, -2.351523, 0.003192, 2.738838, 0.765484]
    duration: 0.48
    spread: 0.000255
    instances: 50
    spreads: {world: 0.041129, start: 0.000255, kettle: 0.002699, hand: 0.060328}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m24:
    primitive: m24
    frame: start
    offset: [0.000103, -9.0e-06, 0.002586]
    orientation: [1.0, 3.0e-06, -0.000224, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.014008, 0.371354, -0.003061, -2.353098, 0.002812, 2.726212, 0.765853]
    duration: 0.24
    spread: 0.000867
    instances: 50
    spreads: {world: 0.041248, start: 0.000867, kettle: 0.003249, hand: 0.060195}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m25:
    primitive: m25
    frame: hand
    offset: [-0.005053, -0.000335, 0.125952]
    orientation: [1.0, -1.1e-05, 0.0004, -8.0e-06]
    gripper_command: 0.0
    rest: [0.026347, 0.536167, 0.010208, -1.284589, -0.005229, 1.833369, 0.821309]
    duration: 1.38
    spread: 0.001377
    instances: 50
    spreads: {world: 0.048045, start: 0.058488, kettle: 0.05685, hand: 0.001377}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  m26:
    primitive: m26
    frame: hand
    offset: [-0.002962, -0.000264, 0.067957]
    orientation: [1.0, -1.9e-05, 0.000279, -1.0e-06]
    gripper_command: 0.0
    rest: [0.027937, 0.582088, 0.007148, -1.377378, -0.004065, 1.948001, 0.820902]
    duration: 0.6
    spread: 0.000832
    instances: 50
    spreads: {world: 0.048323, start: 0.001123, kettle: 0.059485, hand: 0.000832}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  m27:
    primitive: m27
    frame: start
    offset: [-0.002971, -0.000162, -0.000397]
    orientation: [1.0, -1.4e-05, 0.000284, -4.0e-06]
    gripper_command: 0.08
    rest: [0.028374, 0.573077, 0.006433, -1.39702, -0.003598, 1.956723, 0.820511]
    duration: 0.56
    spread: 0.000671
    instances: 50
    spreads: {world: 0.048173, start: 0.000671, kettle: 0.059303, hand: 0.001239}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  m28:
    primitive: m28
    frame: start
    offset: [-0.000337, 4.0e-05, 0.039521]
    orientation: [1.0, -1.8e-05, 0.000352, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028762, 0.544332, 0.006278, -1.329112, -0.003314, 1.869989, 0.820135]
    duration: 0.68
    spread: 0.000526
    instances: 50
    spreads: {world: 0.04793, start: 0.000526, teabag: 0.003376, cup: 0.000907, kettle: 0.059339, hand: 0.001459}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff00/m00:
    primitive: m00
    frame: teabag
    offset: [0.001049, 7.1e-05, 0.027483]
    orientation: [1.0, -9.5e-05, -0.000317, 8.0e-05]
    gripper_command: 0.08
    rest: [-0.430342, 0.496679, -0.096396, -2.232121, 0.111063, 2.725985, 0.157569]
    duration: 1.8
    spread: 0.002558
    instances: 45
    spreads: {world: 0.025337, start: 0.025326, teabag: 0.002558, cup: 0.032489, kettle: 0.072563, hand: 0.059829}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff00/m20:
    primitive: m20
    frame: start
    offset: [-0.003234, -0.216095, 0.002876]
    orientation: [1.0, -0.000122, -0.000129, 1.1e-05]
    gripper_command: 0.08
    rest: [-0.019258, 0.07904, -0.038373, -2.348165, 0.004925, 2.426869, 0.729332]
    duration: 1.08
    spread: 0.010621
    instances: 5
    spreads: {world: 0.014003, start: 0.010621, teabag: 0.018052, cup: 0.01409, kettle: 0.015221, hand: 0.014003}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff00/m21:
    primitive: m21
    frame: cup
    offset: [0.000101, -1.2e-05, 0.001612]
    orientation: [1.0, -7.0e-06, -0.000213, 1.1e-05]
    gripper_command: 0.08
    rest: [-0.02836, 0.388684, -0.011766, -2.345652, 0.011392, 2.73379, 0.735213]
    duration: 0.72
    spread: 0.000289
    instances: 10
    spreads: {world: 0.022249, start: 0.005243, teabag: 0.00364, cup: 0.000289, kettle: 0.003162, hand: 0.067098}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff01/m01:
    primitive: m01
    frame: start
    offset: [-0.000183, -0.000165, -0.018325]
    orientation: [1.0, -6.8e-05, -0.000299, 8.4e-05]
    gripper_command: 0.08
    rest: [-0.349672, 0.53153, -0.047204, -2.243273, 0.065723, 2.772953, 0.338162]
    duration: 0.44
    spread: 0.000612
    instances: 10
    spreads: {world: 0.00958, start: 0.000612, teabag: 0.001957, cup: 0.007848, kettle: 0.014741, hand: 0.023155}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff02/m02:
    primitive: m02
    frame: start
    offset: [-8.6e-05, -0.000109, -0.002126]
    orientation: [1.0, -9.8e-05, -0.000327, 9.9e-05]
    gripper_command: 0.0
    rest: [-0.49393, 0.53691, -0.038943, -2.239012, 0.054117, 2.774052, 0.20045]
    duration: 0.56
    spread: 0.000621
    instances: 27
    spreads: {world: 0.025569, start: 0.000621, cup: 0.066301, kettle: 0.06254, hand: 0.059309}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff03/m03:
    primitive: m03
    frame: start
    offset: [0.001156, 0.006226, 0.125707]
    orientation: [1.0, -0.000146, -0.000235, 0.000119]
    gripper_command: 0.0
    rest: [-0.455381, 0.228183, -0.090678, -2.293719, 0.033472, 2.520512, 0.211574]
    duration: 0.74
    spread: 0.006941
    instances: 16
    spreads: {world: 0.015601, start: 0.006941, cup: 0.035526, kettle: 0.030427, hand: 0.049634}
    keeps: {teabag_cup_distance: 0.017422, cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff04/m03:
    primitive: m03
    frame: world
    offset: [0.525645, -0.198913, 0.169029]
    orientation: [1.0, 1.0e-05, -0.000126, -1.1e-05]
    gripper_command: 0.0
    rest: [-0.315554, 0.253298, -0.054285, -2.177871, 0.018929, 2.430612, 0.402145]
    duration: 0.92
    spread: 0.019449
    instances: 9
    spreads: {world: 0.019449, start: 0.022111, cup: 0.023195, kettle: 0.02595, hand: 0.043955}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff04/m04:
    primitive: m04
    frame: cup
    offset: [0.000451, -0.000131, 0.085108]
    orientation: [1.0, -0.000118, -0.000165, 2.5e-05]
    gripper_command: 0.0
    rest: [-0.031636, 0.17596, 0.017514, -2.360576, -0.005709, 2.54154, 0.769275]
    duration: 1.08
    spread: 0.006439
    instances: 50
    spreads: {world: 0.042471, start: 0.072086, cup: 0.006439, kettle: 0.050578, hand: 0.060583}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff05/m05:
    primitive: m05
    frame: start
    offset: [4.3e-05, 2.7e-05, 0.000937]
    orientation: [1.0, -5.0e-06, -0.000166, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.023124, 0.170814, 0.004885, -2.364971, -0.002038, 2.54076, 0.766569]
    duration: 0.48
    spread: 0.000252
    instances: 46
    spreads: {world: 0.041348, start: 0.000252, cup: 0.006503, kettle: 0.053131, hand: 0.054018}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff06/m06:
    primitive: m06
    frame: start
    offset: [-0.00027, 0.00023, 0.030144]
    orientation: [1.0, -1.0e-05, -0.000146, 2.0e-06]
    gripper_command: 0.08
    rest: [-0.009351, 0.106158, 0.002106, -2.350659, -0.000447, 2.461774, 0.777959]
    duration: 0.52
    spread: 0.000677
    instances: 45
    spreads: {world: 0.03943, start: 0.000677, teabag: 0.010131, cup: 0.006727, kettle: 0.055666, hand: 0.078025}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff06/m10:
    primitive: m10
    frame: start
    offset: [0.001246, -0.001705, 0.125234]
    orientation: [1.0, 0.000231, -0.000128, -3.9e-05]
    gripper_command: 0.0
    rest: [0.277737, -0.085785, 0.221155, -2.355911, 0.024868, 2.260354, 1.279518]
    duration: 1.08
    spread: 0.013055
    instances: 15
    spreads: {world: 0.027095, start: 0.013055, teabag: 0.07584, cup: 0.065742, hand: 0.040619}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff07/m07:
    primitive: m07
    frame: kettle
    offset: [0.000708, -0.001384, 0.134581]
    orientation: [1.0, 0.000166, -0.000113, -4.6e-05]
    gripper_command: 0.08
    rest: [0.228505, -0.083501, 0.246359, -2.354414, 0.030218, 2.252522, 1.248106]
    duration: 1.04
    spread: 0.015926
    instances: 50
    spreads: {world: 0.034848, start: 0.046355, teabag: 0.069433, cup: 0.047993, kettle: 0.015926, hand: 0.050171}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff08/m08:
    primitive: m08
    frame: kettle
    offset: [1.8e-05, 0.000148, 0.014235]
    orientation: [1.0, 6.4e-05, -0.000248, -6.8e-05]
    gripper_command: 0.08
    rest: [0.248928, 0.131538, 0.204195, -2.46512, -0.050075, 2.593079, 1.283114]
    duration: 1.2
    spread: 0.002732
    instances: 11
    spreads: {world: 0.020084, start: 0.016623, teabag: 0.041495, cup: 0.021033, kettle: 0.002732, hand: 0.028957}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff09/m09:
    primitive: m09
    frame: start
    offset: [-7.8e-05, 6.1e-05, -0.001744]
    orientation: [1.0, 0.000139, -0.000265, -6.8e-05]
    gripper_command: 0.0
    rest: [0.294791, 0.147693, 0.191239, -2.448279, -0.053739, 2.59141, 1.298112]
    duration: 0.52
    spread: 0.000357
    instances: 30
    spreads: {world: 0.029604, start: 0.000357, teabag: 0.07578, cup: 0.051594, hand: 0.039861}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff10/m06:
    primitive: m06
    frame: start
    offset: [-0.000903, 0.002263, 0.032084]
    orientation: [1.0, -3.5e-05, -0.000144, 8.0e-06]
    gripper_command: 0.08
    rest: [-0.030867, 0.114016, -0.008436, -2.353265, 0.001484, 2.473479, 0.744378]
    duration: 0.56
    spread: 0.003492
    instances: 4
    spreads: {world: 0.004527, start: 0.003492, teabag: 0.00493, cup: 0.006855, kettle: 0.00693, hand: 0.00693}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff10/m10:
    primitive: m10
    frame: start
    offset: [0.001274, -0.002411, 0.120872]
    orientation: [1.0, 0.000196, -0.000132, -3.2e-05]
    gripper_command: 0.0
    rest: [0.229309, -0.14613, 0.217521, -2.393534, 0.039982, 2.264333, 1.20541]
    duration: 1.02
    spread: 0.009437
    instances: 8
    spreads: {world: 0.01878, start: 0.009437, teabag: 0.022906, cup: 0.020553, hand: 0.026994}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff11/m11:
    primitive: m11
    frame: cup
    offset: [-8.3e-05, 0.109639, 0.128301]
    orientation: [1.0, 0.000141, -0.000123, -4.8e-05]
    gripper_command: 0.0
    rest: [0.105106, 0.105085, 0.086088, -2.321223, -0.012994, 2.422366, 0.986379]
    duration: 1.02
    spread: 0.005655
    instances: 50
    spreads: {world: 0.040337, start: 0.051559, teabag: 0.010975, cup: 0.005655, hand: 0.06469}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff11/m16:
    primitive: m16
    frame: cup
    offset: [-0.000104, 0.219547, 0.094998]
    orientation: [0.999909, 7.8e-05, -0.000189, -0.013461]
    gripper_command: 0.0
    rest: [0.221519, 0.238265, 0.142729, -2.247632, -0.01458, 2.493509, 1.140465]
    duration: 1.12
    spread: 0.003545
    instances: 15
    spreads: {world: 0.020555, start: 0.007315, teabag: 0.007162, cup: 0.003545, hand: 0.056065}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff12/m12:
    primitive: m12
    frame: start
    offset: [-2.2e-05, 5.5e-05, -0.0013]
    orientation: [0.999999, 0.000102, -2.5e-05, -0.001314]
    gripper_command: 0.0
    rest: [0.113551, 0.104677, 0.092234, -2.337869, -0.008374, 2.44198, 0.994271]
    duration: 0.48
    spread: 0.001337
    instances: 39
    spreads: {world: 0.0269, start: 0.001337, teabag: 0.00778, cup: 0.004228, hand: 0.078372}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff12/m17:
    primitive: m17
    frame: cup
    offset: [1.0e-06, 0.219538, 0.085409]
    orientation: [1.0, 0.000111, -0.000181, -0.000692]
    gripper_command: 0.0
    rest: [0.24516, 0.258573, 0.139704, -2.242676, -0.054959, 2.503541, 1.209286]
    duration: 0.16
    spread: 0.000454
    instances: 34
    spreads: {world: 0.02252, start: 0.003831, teabag: 0.004178, cup: 0.000454, hand: 0.058297}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff12/m22:
    primitive: m22
    frame: cup
    offset: [0.000201, 2.5e-05, 0.001334]
    orientation: [1.0, -2.0e-06, -0.000229, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.011527, 0.384169, -0.004098, -2.358031, 0.004054, 2.741639, 0.767325]
    duration: 0.52
    spread: 0.000291
    instances: 49
    spreads: {world: 0.044352, start: 0.000412, teabag: 0.003233, cup: 0.000291, kettle: 0.002632, hand: 0.052326}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff12/m24:
    primitive: m24
    frame: start
    offset: [8.0e-05, 4.3e-05, 0.001928]
    orientation: [1.0, 1.1e-05, -0.0002, -1.9e-05]
    gripper_command: 0.0
    rest: [0.056077, 0.423803, 0.009166, -2.237892, -0.008189, 2.680012, 0.857697]
    duration: 0.16
    spread: 0.001023
    instances: 11
    spreads: {world: 0.049159, start: 0.001023, kettle: 0.003054, hand: 0.061692}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff13/m13:
    primitive: m13
    frame: start
    offset: [-5.9e-05, -0.124637, 0.072155]
    orientation: [-0.793895, 0.0, 1.8e-05, 0.608054]
    gripper_command: 0.0
    rest: [-0.291974, 0.28717, -0.114105, -2.134141, 1.123605, 1.499041, -0.138629]
    duration: 2.32
    spread: 0.002331
    instances: 25
    spreads: {world: 0.026655, start: 0.002331, teabag: 0.007552, cup: 0.005024, hand: 0.041024}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff14/m14:
    primitive: m14
    frame: start
    offset: [-0.000644, 1.6e-05, 0.001905]
    orientation: [-0.792926, 9.8e-05, 0.000136, 0.609318]
    gripper_command: 0.0
    rest: [-0.396926, 0.305228, -0.046833, -2.070016, 1.075982, 1.478441, -0.129852]
    duration: 0.92
    spread: 0.000932
    instances: 41
    spreads: {world: 0.030423, start: 0.000932, teabag: 0.009045, cup: 0.005785, hand: 0.06478}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff15/m15:
    primitive: m15
    frame: start
    offset: [-9.1e-05, 0.00207, 0.097342]
    orientation: [0.878827, -0.000188, -0.000371, -0.47714]
    gripper_command: 0.0
    rest: [-0.308906, 0.059038, -0.060813, -2.041714, 0.905609, 1.61356, 0.160113]
    duration: 0.7
    spread: 0.001611
    instances: 50
    spreads: {world: 0.034807, start: 0.001611, teabag: 0.008836, cup: 0.005872, hand: 0.064569}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff16/m16:
    primitive: m16
    frame: cup
    offset: [-7.9e-05, 0.21951, 0.099137]
    orientation: [0.999829, 7.8e-05, -0.000213, -0.018498]
    gripper_command: 0.0
    rest: [0.248077, 0.249035, 0.158964, -2.235284, -0.005798, 2.488207, 1.216431]
    duration: 1.08
    spread: 0.007658
    instances: 30
    spreads: {world: 0.029049, start: 0.009773, teabag: 0.009574, cup: 0.007658, hand: 0.04368}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff16/m21:
    primitive: m21
    frame: cup
    offset: [0.000159, 7.0e-06, 0.001441]
    orientation: [1.0, 2.0e-06, -0.000211, 0.0]
    gripper_command: 0.08
    rest: [-0.007787, 0.387477, -0.005784, -2.351209, 0.005723, 2.738104, 0.766553]
    duration: 0.76
    spread: 0.000461
    instances: 38
    spreads: {world: 0.044753, start: 0.008536, teabag: 0.003293, cup: 0.000461, kettle: 0.002573, hand: 0.05936}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff17/m18:
    primitive: m18
    frame: start
    offset: [4.4e-05, -5.5e-05, -0.006548]
    orientation: [1.0, 5.1e-05, -0.000172, -6.5e-05]
    gripper_command: 0.08
    rest: [0.261949, 0.280923, 0.115095, -2.239429, -0.054048, 2.505818, 1.209414]
    duration: 0.48
    spread: 0.001988
    instances: 45
    spreads: {world: 0.036461, start: 0.001988, teabag: 0.005041, cup: 0.002094, hand: 0.063253}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff18/m19:
    primitive: m19
    frame: cup
    offset: [-6.7e-05, 0.219667, 0.133811]
    orientation: [1.0, 5.2e-05, -0.000128, -6.1e-05]
    gripper_command: 0.08
    rest: [0.245153, 0.169382, 0.129164, -2.223607, -0.030765, 2.391656, 1.180514]
    duration: 0.38
    spread: 0.000592
    instances: 16
    spreads: {world: 0.01071, start: 0.002002, teabag: 0.003163, cup: 0.000592, kettle: 0.002868, hand: 0.037258}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff19/m20:
    primitive: m20
    frame: start
    offset: [0.001056, -0.217623, -0.006294]
    orientation: [1.0, -9.1e-05, -0.000125, 3.0e-06]
    gripper_command: 0.08
    rest: [0.009102, 0.122528, -0.009047, -2.344018, 0.000724, 2.424226, 0.78331]
    duration: 1.12
    spread: 0.012274
    instances: 41
    spreads: {world: 0.044896, start: 0.012274, teabag: 0.017835, cup: 0.012284, kettle: 0.013183, hand: 0.055098}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff20/m23:
    primitive: m23
    frame: start
    offset: [4.6e-05, -5.0e-05, -0.000111]
    orientation: [1.0, 1.0e-06, -0.000187, 1.0e-05]
    gripper_command: 0.0
    rest: [-0.016527, 0.384216, -0.00396, -2.358151, 0.00368, 2.74177, 0.761726]
    duration: 0.48
    spread: 0.000208
    instances: 40
    spreads: {world: 0.036024, start: 0.000208, kettle: 0.002717, hand: 0.064462}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff21/m24:
    primitive: m24
    frame: start
    offset: [0.000137, -4.1e-05, 0.00261]
    orientation: [1.0, -2.0e-06, -0.000225, 6.0e-06]
    gripper_command: 0.0
    rest: [-0.016925, 0.369861, -0.003882, -2.357225, 0.003532, 2.726963, 0.761633]
    duration: 0.28
    spread: 0.000841
    instances: 39
    spreads: {world: 0.035983, start: 0.000841, kettle: 0.003205, hand: 0.065214}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff22/m25:
    primitive: m25
    frame: hand
    offset: [-0.005356, -0.000172, 0.125904]
    orientation: [1.0, -1.1e-05, 0.000428, -6.0e-06]
    gripper_command: 0.0
    rest: [0.023692, 0.514552, 0.007827, -1.274128, -0.004606, 1.800371, 0.821225]
    duration: 1.38
    spread: 0.001349
    instances: 30
    spreads: {world: 0.032846, start: 0.041463, kettle: 0.041605, hand: 0.001349}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff23/m03:
    primitive: m03
    frame: start
    offset: [0.001515, 0.006341, 0.122961]
    orientation: [1.0, -0.00011, -0.000237, 0.000105]
    gripper_command: 0.0
    rest: [-0.456934, 0.229276, -0.094409, -2.291431, 0.033488, 2.519801, 0.217613]
    duration: 0.72
    spread: 0.011029
    instances: 9
    spreads: {world: 0.01479, start: 0.011029, cup: 0.051826, kettle: 0.02777, hand: 0.032498}
    keeps: {teabag_cup_distance: 0.017422, cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff23/m26:
    primitive: m26
    frame: hand
    offset: [-0.002966, -0.000282, 0.067979]
    orientation: [1.0, -1.9e-05, 0.000279, -2.0e-06]
    gripper_command: 0.0
    rest: [0.028949, 0.596428, 0.005877, -1.376244, -0.003708, 1.960297, 0.82048]
    duration: 0.56
    spread: 0.000838
    instances: 45
    spreads: {world: 0.048362, start: 0.001116, kettle: 0.077173, hand: 0.000838}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff24/m27:
    primitive: m27
    frame: start
    offset: [-0.002971, -0.000148, -0.000397]
    orientation: [1.0, -1.5e-05, 0.000296, -3.0e-06]
    gripper_command: 0.08
    rest: [0.027771, 0.573077, 0.005416, -1.393756, -0.003352, 1.956723, 0.820181]
    duration: 0.56
    spread: 0.00068
    instances: 44
    spreads: {world: 0.047999, start: 0.00068, kettle: 0.064411, hand: 0.001268}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff25/m28:
    primitive: m28
    frame: start
    offset: [-0.000337, 4.0e-05, 0.039521]
    orientation: [1.0, -1.8e-05, 0.000352, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028762, 0.544332, 0.006278, -1.329112, -0.003314, 1.869989, 0.820135]
    duration: 0.68
    spread: 0.000526
    instances: 50
    spreads: {world: 0.04793, start: 0.000526, teabag: 0.003376, cup: 0.000907, kettle: 0.059339, hand: 0.001459}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff26/m03:
    primitive: m03
    frame: start
    offset: [0.000722, 0.006714, 0.136962]
    orientation: [1.0, -0.000158, -0.000184, 0.000112]
    gripper_command: 0.0
    rest: [-0.37383, 0.221157, -0.084485, -2.275821, 0.025317, 2.486757, 0.308689]
    duration: 0.76
    spread: 0.0056
    instances: 11
    spreads: {world: 0.034817, start: 0.0056, cup: 0.033003, kettle: 0.071045, hand: 0.072776}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff27/m09:
    primitive: m09
    frame: start
    offset: [2.0e-05, 1.6e-05, -0.001921]
    orientation: [1.0, 0.000221, -0.000254, -6.4e-05]
    gripper_command: 0.0
    rest: [0.296424, 0.14955, 0.193799, -2.44483, -0.054346, 2.590581, 1.291386]
    duration: 0.48
    spread: 0.00055
    instances: 13
    spreads: {world: 0.024788, start: 0.00055, teabag: 0.07173, cup: 0.04506, kettle: 0.001373, hand: 0.041175}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff28/m10:
    primitive: m10
    frame: start
    offset: [0.000858, -0.002635, 0.123187]
    orientation: [1.0, 0.000223, -0.000119, -2.9e-05]
    gripper_command: 0.0
    rest: [0.230069, -0.139066, 0.214786, -2.366669, 0.03754, 2.251811, 1.207377]
    duration: 1.0
    spread: 0.003501
    instances: 7
    spreads: {world: 0.020309, start: 0.003501, teabag: 0.045925, cup: 0.023489, hand: 0.029883}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff29/m02:
    primitive: m02
    frame: start
    offset: [5.2e-05, 0.000298, -0.001253]
    orientation: [1.0, -0.000102, -0.000306, 9.3e-05]
    gripper_command: 0.0
    rest: [-0.514616, 0.541894, -0.040277, -2.222503, 0.053002, 2.763698, 0.185992]
    duration: 0.6
    spread: 0.001318
    instances: 22
    spreads: {world: 0.035148, start: 0.001318, cup: 0.044595, kettle: 0.069942, hand: 0.053849}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff30/m03:
    primitive: m03
    frame: start
    offset: [0.00023, 0.004753, 0.129036]
    orientation: [1.0, -0.000102, -0.000188, 8.2e-05]
    gripper_command: 0.0
    rest: [-0.332074, 0.21565, -0.070055, -2.287414, 0.025462, 2.495901, 0.364255]
    duration: 0.8
    spread: 0.002686
    instances: 5
    spreads: {world: 0.016847, start: 0.002686, cup: 0.014658, kettle: 0.02708, hand: 0.041986}
    keeps: {teabag_cup_distance: 0.017422, cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff30/m26:
    primitive: m26
    frame: hand
    offset: [-0.002784, -0.000203, 0.067993]
    orientation: [1.0, -2.7e-05, 0.000267, 4.0e-06]
    gripper_command: 0.0
    rest: [0.026821, 0.534781, 0.00862, -1.419324, -0.004515, 1.932405, 0.821385]
    duration: 0.64
    spread: 0.000765
    instances: 4
    spreads: {world: 0.03678, start: 0.001349, kettle: 0.034712, hand: 0.000765}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff31/m08:
    primitive: m08
    frame: kettle
    offset: [0.000157, -0.000769, 0.014245]
    orientation: [1.0, 7.1e-05, -0.000247, -7.4e-05]
    gripper_command: 0.08
    rest: [0.286412, 0.144416, 0.204876, -2.443728, -0.061627, 2.584134, 1.303305]
    duration: 1.2
    spread: 0.003092
    instances: 32
    spreads: {world: 0.024581, start: 0.015792, teabag: 0.078446, cup: 0.054505, kettle: 0.003092, hand: 0.042076}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff32/m23:
    primitive: m23
    frame: start
    offset: [9.5e-05, 4.7e-05, 0.000216]
    orientation: [1.0, 1.9e-05, -0.000206, -1.9e-05]
    gripper_command: 0.0
    rest: [0.056584, 0.449724, 0.009261, -2.233131, -0.008593, 2.683236, 0.858202]
    duration: 0.52
    spread: 0.000547
    instances: 10
    spreads: {world: 0.049454, start: 0.000547, kettle: 0.003184, hand: 0.062438}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff33/m00:
    primitive: m00
    frame: world
    offset: [0.439781, -0.295687, 0.041527]
    orientation: [1.0, -0.000101, -0.000362, 7.7e-05]
    gripper_command: 0.08
    rest: [-0.454376, 0.478936, -0.122488, -2.270376, 0.143777, 2.741813, 0.090854]
    duration: 1.66
    spread: 0.002664
    instances: 4
    spreads: {world: 0.002664, start: 0.00271, teabag: 0.002665, cup: 0.002664, kettle: 0.002664, hand: 0.002664}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff34/m01:
    primitive: m01
    frame: start
    offset: [-8.0e-05, -9.0e-05, -0.017665]
    orientation: [1.0, -9.7e-05, -0.000346, 9.6e-05]
    gripper_command: 0.08
    rest: [-0.48487, 0.536587, -0.068487, -2.234975, 0.090584, 2.767493, 0.158767]
    duration: 0.4
    spread: 0.000764
    instances: 39
    spreads: {world: 0.018141, start: 0.000764, teabag: 0.002711, cup: 0.029936, kettle: 0.030719, hand: 0.047689}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff34/m17:
    primitive: m17
    frame: start
    offset: [-5.8e-05, -0.000123, -0.018291]
    orientation: [0.999994, 0.000131, -0.000182, -0.00339]
    gripper_command: 0.0
    rest: [0.316723, 0.278146, 0.155538, -2.215941, -0.060642, 2.492353, 1.29717]
    duration: 0.24
    spread: 0.000518
    instances: 3
    spreads: {world: 0.000621, start: 0.000518, teabag: 0.002775, cup: 0.000641, hand: 0.000639}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff35/m12:
    primitive: m12
    frame: cup
    offset: [-7.8e-05, 0.110182, 0.126359]
    orientation: [1.0, 7.0e-05, -5.1e-05, -0.000309]
    gripper_command: 0.0
    rest: [0.104303, 0.253576, 0.067084, -2.121866, -0.019164, 2.374943, 0.969519]
    duration: 0.54
    spread: 0.003704
    instances: 10
    spreads: {world: 0.013346, start: 0.006461, teabag: 0.005337, cup: 0.003704, hand: 0.051894}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff35/m16:
    primitive: m16
    frame: world
    offset: [0.562593, 0.244623, 0.177712]
    orientation: [0.999055, 5.3e-05, -0.000188, -0.043472]
    gripper_command: 0.0
    rest: [0.276417, 0.363071, 0.12337, -1.9959, 0.054612, 2.388345, 1.137298]
    duration: 1.08
    spread: 0.006023
    instances: 5
    spreads: {world: 0.006023, start: 0.008756, teabag: 0.025251, cup: 0.006024, hand: 0.006023}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff35/m17:
    primitive: m17
    frame: cup
    offset: [-0.000396, 0.219319, 0.087459]
    orientation: [0.999994, 0.000118, -0.000118, -0.003447]
    gripper_command: 0.0
    rest: [0.326679, 0.408081, 0.08673, -2.008826, -0.044734, 2.416126, 1.220991]
    duration: 0.32
    spread: 0.000827
    instances: 10
    spreads: {world: 0.035409, start: 0.005152, teabag: 0.002247, cup: 0.000827, hand: 0.066047}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_kettle_distance: 0.017422,
      cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff36/m19:
    primitive: m19
    frame: cup
    offset: [-0.000297, 0.219323, 0.133906]
    orientation: [1.0, 5.5e-05, -8.0e-05, -7.4e-05]
    gripper_command: 0.08
    rest: [0.293347, 0.31336, 0.114319, -2.029777, -0.038264, 2.34522, 1.224105]
    duration: 0.4
    spread: 0.001044
    instances: 34
    spreads: {world: 0.051555, start: 0.002542, teabag: 0.00505, cup: 0.001044, kettle: 0.003311, hand: 0.062913}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff38/m08:
    primitive: m08
    frame: kettle
    offset: [0.000498, -0.000665, 0.013881]
    orientation: [1.0, 6.1e-05, -0.000232, -7.5e-05]
    gripper_command: 0.08
    rest: [0.291191, 0.216747, 0.192457, -2.339027, -0.066362, 2.549177, 1.315412]
    duration: 1.14
    spread: 0.002437
    instances: 6
    spreads: {world: 0.054996, start: 0.011042, teabag: 0.086646, cup: 0.078229, kettle: 0.002437, hand: 0.075931}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff39/m10:
    primitive: m10
    frame: start
    offset: [0.001256, -0.002601, 0.128363]
    orientation: [1.0, 0.00023, -0.00012, -5.1e-05]
    gripper_command: 0.0
    rest: [0.293934, 0.000909, 0.218342, -2.305476, 6.9e-05, 2.243704, 1.294375]
    duration: 1.16
    spread: 0.011367
    instances: 15
    spreads: {world: 0.037633, start: 0.011367, teabag: 0.081608, cup: 0.075037, hand: 0.060272}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff40/m13:
    primitive: m13
    frame: world
    offset: [0.508151, -0.030024, 0.258963]
    orientation: [-0.795516, 9.0e-06, -0.0, 0.605932]
    gripper_command: 0.0
    rest: [-0.350157, 0.329667, -0.102126, -2.059007, 1.075001, 1.457813, -0.127808]
    duration: 2.32
    spread: 0.003351
    instances: 5
    spreads: {world: 0.003351, start: 0.005339, teabag: 0.006601, cup: 0.003356, hand: 0.003351}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff40/m14:
    primitive: m14
    frame: start
    offset: [-0.000461, 0.000263, 0.015099]
    orientation: [-0.802062, 0.000102, 0.000138, 0.597241]
    gripper_command: 0.0
    rest: [-0.430701, 0.382877, 0.083366, -1.943775, 1.119204, 1.540277, -0.02021]
    duration: 0.92
    spread: 0.00373
    instances: 6
    spreads: {world: 0.032303, start: 0.00373, teabag: 0.008723, cup: 0.004963, hand: 0.059218}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff41/m18:
    primitive: m18
    frame: cup
    offset: [-0.000138, 0.219202, 0.090162]
    orientation: [1.0, 6.1e-05, -0.000179, -7.7e-05]
    gripper_command: 0.08
    rest: [0.335853, 0.297453, 0.136881, -2.213444, -0.060191, 2.49743, 1.292181]
    duration: 0.6
    spread: 0.006047
    instances: 3
    spreads: {world: 0.016207, start: 0.009286, teabag: 0.006053, cup: 0.006047, hand: 0.039209}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff42/m25:
    primitive: m25
    frame: hand
    offset: [-0.004654, -0.00083, 0.125983]
    orientation: [1.0, -1.2e-05, 0.000393, -4.2e-05]
    gripper_command: 0.0
    rest: [0.087295, 0.561117, 0.034985, -1.295189, -0.018655, 1.85682, 0.909644]
    duration: 1.38
    spread: 0.001408
    instances: 16
    spreads: {world: 0.018765, start: 0.035278, kettle: 0.036424, hand: 0.001408}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff43/m09:
    primitive: m09
    frame: start
    offset: [9.0e-06, 0.000253, -0.007242]
    orientation: [1.0, 0.000154, -0.000217, -7.4e-05]
    gripper_command: 0.0
    rest: [0.322039, 0.277607, 0.161047, -2.251574, -0.063881, 2.524127, 1.275343]
    duration: 0.68
    spread: 0.001058
    instances: 7
    spreads: {world: 0.042713, start: 0.001058, teabag: 0.091168, cup: 0.085885, kettle: 0.001164, hand: 0.065797}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff44/m05:
    primitive: m05
    frame: start
    offset: [-0.000201, -5.4e-05, 0.015261]
    orientation: [1.0, -0.0, -0.000111, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.005545, 0.288285, 0.010674, -2.166923, -0.004528, 2.456347, 0.793904]
    duration: 0.76
    spread: 0.004565
    instances: 4
    spreads: {world: 0.028259, start: 0.004565, cup: 0.005697, kettle: 0.022878, hand: 0.036027}
    keeps: {cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff45/m10:
    primitive: m10
    frame: world
    offset: [0.409442, 0.234832, 0.270252]
    orientation: [1.0, 0.000231, -0.000138, -2.1e-05]
    gripper_command: 0.0
    rest: [0.260412, -0.167121, 0.254277, -2.404, 0.054356, 2.245418, 1.264798]
    duration: 1.2
    spread: 0.002611
    instances: 3
    spreads: {world: 0.002611, start: 0.002829, teabag: 0.01468, cup: 0.002611, hand: 0.002611}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422,
      kettle_hand_distance: 0.017422}
  aff46/m13:
    primitive: m13
    frame: start
    offset: [8.0e-06, -0.12512, 0.072482]
    orientation: [-0.792698, 1.7e-05, 9.0e-06, 0.609614]
    gripper_command: 0.0
    rest: [-0.393537, 0.376836, -0.016738, -1.988937, 1.082983, 1.459479, -0.083884]
    duration: 2.24
    spread: 0.002683
    instances: 20
    spreads: {world: 0.037038, start: 0.002683, teabag: 0.008655, cup: 0.004704, hand: 0.046402}
    keeps: {teabag_cup_distance: 0.017422, teabag_hand_distance: 0.017422, cup_hand_distance: 0.017422}
  aff47/m27:
    primitive: m27
    frame: start
    offset: [-0.002966, -0.000327, -0.00036]
    orientation: [1.0, -6.0e-06, 0.000271, -2.0e-05]
    gripper_command: 0.08
    rest: [0.056983, 0.572868, 0.013642, -1.419245, -0.007675, 1.967088, 0.856477]
    duration: 0.6
    spread: 0.000656
    instances: 6
    spreads: {world: 0.041174, start: 0.000656, kettle: 0.057594, hand: 0.000926}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff48/m20:
    primitive: m20
    frame: start
    offset: [-0.004333, -0.215853, -0.006477]
    orientation: [1.0, -0.000108, -0.000145, 4.0e-06]
    gripper_command: 0.08
    rest: [-0.003347, 0.04106, -0.028959, -2.422431, 0.001922, 2.444995, 0.750866]
    duration: 1.16
    spread: 0.003983
    instances: 4
    spreads: {world: 0.008643, start: 0.003983, teabag: 0.010898, cup: 0.007831, kettle: 0.009508, hand: 0.008643}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff52/m25:
    primitive: m25
    frame: hand
    offset: [-0.005128, -0.000264, 0.125289]
    orientation: [1.0, -2.0e-06, 0.000462, 0.0]
    gripper_command: 0.0
    rest: [0.028734, 0.612531, 0.007126, -1.185948, -0.004221, 1.807883, 0.820853]
    duration: 1.36
    spread: 0.000803
    instances: 3
    spreads: {world: 0.060973, start: 0.07875, kettle: 0.079804, hand: 0.000803}
    keeps: {teabag_cup_distance: 0.017422, kettle_hand_distance: 0.017422}
  aff53/m17:
    primitive: m17
    frame: cup
    offset: [-0.000446, 0.219463, 0.087205]
    orientation: [0.999994, 9.7e-05, -0.000118, -0.00339]
    gripper_command: 0.0
    rest: [0.277919, 0.382936, 0.085135, -2.047385, -0.039669, 2.429419, 1.172133]
    duration: 0.32
    spread: 0.00013
    instances: 3
    spreads: {world: 0.001417, start: 0.001253, teabag: 0.001203, cup: 0.00013, hand: 0.001558}
    keeps: {teabag_cup_distance: 0.017422, teabag_kettle_distance: 0.017422, teabag_hand_distance: 0.017422,
      cup_kettle_distance: 0.017422, cup_hand_distance: 0.017422, kettle_hand_distance: 0.017422}
