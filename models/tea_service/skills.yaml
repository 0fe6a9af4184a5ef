format: skilligent.skills/1
skills:
  m00:
    primitive: m00
    frame: teabag
    offset: [0.000967, 0.0003, 0.027575]
    orientation: [1.0, -9.5e-05, -0.000321, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.430335, 0.486862, -0.104574, -2.245959, 0.121023, 2.728148, 0.151131]
    duration: 1.66
    spread: 0.002695
    instances: 50
    spreads: {world: 0.026923, start: 0.026933, teabag: 0.002695, cup: 0.063817, kettle: 0.073558, hand: 0.064741}
  m01:
    primitive: m01
    frame: start
    offset: [-3.2e-05, -1.8e-05, -0.018202]
    orientation: [1.0, -9.6e-05, -0.000334, 9.5e-05]
    gripper_command: 0.08
    rest: [-0.471964, 0.536587, -0.065432, -2.230107, 0.087671, 2.76059, 0.167347]
    duration: 0.44
    spread: 0.000724
    instances: 53
    spreads: {world: 0.025523, start: 0.000724, teabag: 0.002634, cup: 0.035128, kettle: 0.071473, hand: 0.052325}
  m02:
    primitive: m02
    frame: start
    offset: [-5.5e-05, -8.6e-05, -0.001956]
    orientation: [1.0, -9.8e-05, -0.000319, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.497715, 0.540051, -0.041152, -2.231985, 0.056459, 2.770907, 0.191452]
    duration: 0.52
    spread: 0.000701
    instances: 50
    spreads: {world: 0.026158, start: 0.000701, cup: 0.048817, kettle: 0.070374, hand: 0.056958}
  m03:
    primitive: m03
    frame: start
    offset: [0.001136, 0.00599, 0.132188]
    orientation: [1.0, -0.000138, -0.000217, 0.000113]
    gripper_command: 0.0
    rest: [-0.451234, 0.229757, -0.087362, -2.274302, 0.033443, 2.496079, 0.219417]
    duration: 0.8
    spread: 0.007799
    instances: 50
    spreads: {world: 0.027029, start: 0.007799, cup: 0.050923, kettle: 0.072027, hand: 0.059883}
  m04:
    primitive: m04
    frame: cup
    offset: [0.000219, -0.001185, 0.108806]
    orientation: [1.0, -6.8e-05, -0.00015, 1.2e-05]
    gripper_command: 0.0
    rest: [-0.042378, 0.169835, 0.028725, -2.357757, -0.00599, 2.475993, 0.764349]
    duration: 0.76
    spread: 0.012767
    instances: 63
    spreads: {world: 0.045932, start: 0.074341, cup: 0.012767, kettle: 0.070998, hand: 0.06815}
  m05:
    primitive: m05
    frame: cup
    offset: [0.000287, 0.000134, 0.079853]
    orientation: [1.0, -5.8e-05, -0.000174, 9.0e-06]
    gripper_command: 0.0
    rest: [-0.01198, 0.280135, 0.009308, -2.354823, -0.00433, 2.563788, 0.822445]
    duration: 0.4
    spread: 0.01556
    instances: 79
    spreads: {world: 0.055436, start: 0.027744, cup: 0.01556, kettle: 0.077483, hand: 0.087147}
  m06:
    primitive: m06
    frame: start
    offset: [4.2e-05, 5.9e-05, 0.000773]
    orientation: [1.0, -5.0e-06, -0.000164, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.023124, 0.172252, 0.004915, -2.362174, -0.002064, 2.538443, 0.766569]
    duration: 0.44
    spread: 0.000357
    instances: 50
    spreads: {world: 0.042087, start: 0.000357, cup: 0.00616, kettle: 0.052869, hand: 0.060678}
  m07:
    primitive: m07
    frame: start
    offset: [-0.000124, -2.5e-05, 0.030028]
    orientation: [1.0, -4.0e-06, -0.000145, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.017625, 0.109257, -0.000261, -2.349373, -1.6e-05, 2.463232, 0.765206]
    duration: 0.52
    spread: 0.000595
    instances: 50
    spreads: {world: 0.042568, start: 0.000595, teabag: 0.008691, cup: 0.006481, kettle: 0.053054, hand: 0.060742}
  m08:
    primitive: m08
    frame: kettle
    offset: [-3.7e-05, -0.001996, 0.134581]
    orientation: [1.0, 0.00017, -0.000113, -4.5e-05]
    gripper_command: 0.08
    rest: [0.226114, -0.092432, 0.247091, -2.356577, 0.031679, 2.258527, 1.245844]
    duration: 1.08
    spread: 0.015895
    instances: 50
    spreads: {world: 0.034253, start: 0.050091, teabag: 0.073113, cup: 0.050876, kettle: 0.015895, hand: 0.050395}
  m09:
    primitive: m09
    frame: kettle
    offset: [4.8e-05, -0.000606, 0.014208]
    orientation: [1.0, 7.1e-05, -0.000251, -6.9e-05]
    gripper_command: 0.08
    rest: [0.262602, 0.131687, 0.209889, -2.464554, -0.051813, 2.592888, 1.299139]
    duration: 1.2
    spread: 0.002379
    instances: 36
    spreads: {world: 0.024289, start: 0.018378, teabag: 0.065187, cup: 0.039808, kettle: 0.002379, hand: 0.038844}
  m10:
    primitive: m10
    frame: start
    offset: [-3.7e-05, 5.1e-05, -0.001712]
    orientation: [1.0, 0.000162, -0.000246, -6.8e-05]
    gripper_command: 0.0
    rest: [0.299225, 0.149925, 0.189654, -2.444361, -0.058013, 2.59046, 1.293976]
    duration: 0.56
    spread: 0.000574
    instances: 50
    spreads: {world: 0.032575, start: 0.000574, teabag: 0.075858, cup: 0.052096, hand: 0.042337}
  m11:
    primitive: m11
    frame: start
    offset: [0.001271, -0.001998, 0.128476]
    orientation: [1.0, 0.000227, -0.000133, -3.1e-05]
    gripper_command: 0.0
    rest: [0.248444, -0.125776, 0.22132, -2.37434, 0.036673, 2.25265, 1.23952]
    duration: 1.04
    spread: 0.009707
    instances: 37
    spreads: {world: 0.027277, start: 0.009707, teabag: 0.064884, cup: 0.045306, hand: 0.035605}
  m12:
    primitive: m12
    frame: cup
    offset: [-0.000511, 0.109502, 0.1267]
    orientation: [1.0, 9.2e-05, -7.0e-05, -6.7e-05]
    gripper_command: 0.0
    rest: [0.106188, 0.111007, 0.085763, -2.326429, -0.013774, 2.437056, 0.985652]
    duration: 0.98
    spread: 0.004135
    instances: 72
    spreads: {world: 0.039954, start: 0.0843, teabag: 0.008007, cup: 0.004135, hand: 0.063106}
  m13:
    primitive: m13
    frame: start
    offset: [-4.2e-05, -0.124197, 0.072547]
    orientation: [-0.795442, 5.0e-06, 3.0e-06, 0.60603]
    gripper_command: 0.0
    rest: [-0.350025, 0.33383, -0.103164, -2.058882, 1.091409, 1.489142, -0.125266]
    duration: 2.24
    spread: 0.003368
    instances: 50
    spreads: {world: 0.039813, start: 0.003368, teabag: 0.007663, cup: 0.005597, hand: 0.059491}
  m14:
    primitive: m14
    frame: start
    offset: [-0.000685, 4.7e-05, 0.001797]
    orientation: [-0.794744, 0.0001, 0.000135, 0.606944]
    gripper_command: 0.0
    rest: [-0.402584, 0.33575, -0.034263, -2.057472, 1.075982, 1.486882, -0.117107]
    duration: 0.96
    spread: 0.000946
    instances: 47
    spreads: {world: 0.035439, start: 0.000946, teabag: 0.008049, cup: 0.005543, hand: 0.065603}
  m15:
    primitive: m15
    frame: start
    offset: [-0.00013, 0.001595, 0.097688]
    orientation: [0.876446, -0.000153, -0.000351, -0.4815]
    gripper_command: 0.0
    rest: [-0.310158, 0.074505, -0.06205, -2.039667, 0.908534, 1.603121, 0.155585]
    duration: 0.72
    spread: 0.001264
    instances: 53
    spreads: {world: 0.040961, start: 0.001264, teabag: 0.00904, cup: 0.005797, hand: 0.059836}
  m17:
    primitive: m17
    frame: cup
    offset: [-0.000104, 0.219482, 0.088062]
    orientation: [0.999991, 0.000109, -0.00018, -0.004167]
    gripper_command: 0.0
    rest: [0.260207, 0.268402, 0.131249, -2.229727, -0.046281, 2.49566, 1.209993]
    duration: 1.28
    spread: 0.001264
    instances: 50
    spreads: {world: 0.041122, start: 0.005696, teabag: 0.004651, cup: 0.001264, hand: 0.059946}
  m18:
    primitive: m18
    frame: cup
    offset: [-0.000118, 0.219482, 0.085331]
    orientation: [1.0, 6.2e-05, -0.000121, -7.6e-05]
    gripper_command: 0.032323
    rest: [0.267701, 0.263512, 0.122227, -2.167716, -0.050552, 2.425554, 1.228686]
    duration: 0.48
    spread: 0.000782
    instances: 72
    spreads: {world: 0.06391, start: 0.001618, teabag: 0.022677, cup: 0.000782, hand: 0.069576}
  m19:
    primitive: m19
    frame: start
    offset: [4.0e-06, -4.7e-05, -3.5e-05]
    orientation: [1.0, 5.8e-05, -0.000178, -7.6e-05]
    gripper_command: 0.08
    rest: [0.304173, 0.279512, 0.134006, -2.240056, -0.057768, 2.503184, 1.247077]
    duration: 0.28
    spread: 0.000238
    instances: 36
    spreads: {world: 0.040376, start: 0.000238, teabag: 0.018434, cup: 0.00075, hand: 0.084703}
  m20:
    primitive: m20
    frame: start
    offset: [-5.3e-05, 5.3e-05, 0.049573]
    orientation: [1.0, 5.6e-05, -0.00013, -7.0e-05]
    gripper_command: 0.08
    rest: [0.27, 0.187787, 0.13113, -2.221658, -0.037305, 2.388877, 1.210371]
    duration: 0.52
    spread: 0.000654
    instances: 53
    spreads: {world: 0.043704, start: 0.000654, teabag: 0.004278, cup: 0.000705, kettle: 0.004938, hand: 0.070482}
  m21:
    primitive: m21
    frame: cup
    offset: [-7.6e-05, 0.002341, 0.127013]
    orientation: [1.0, -9.0e-05, -0.00013, 4.0e-06]
    gripper_command: 0.08
    rest: [0.005302, 0.108044, -0.017035, -2.344519, 0.001477, 2.433793, 0.770274]
    duration: 1.06
    spread: 0.012979
    instances: 50
    spreads: {world: 0.040187, start: 0.013071, teabag: 0.017435, cup: 0.012979, kettle: 0.016264, hand: 0.062149}
  m22:
    primitive: m22
    frame: cup
    offset: [0.000227, -1.0e-06, 0.001396]
    orientation: [1.0, -2.0e-06, -0.0002, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.011661, 0.384019, -0.007766, -2.356955, 0.007246, 2.740049, 0.760594]
    duration: 0.84
    spread: 0.000421
    instances: 49
    spreads: {world: 0.045698, start: 0.012334, teabag: 0.00366, cup: 0.000421, kettle: 0.00448, hand: 0.053196}
  m24:
    primitive: m24
    frame: start
    offset: [-6.0e-06, 4.4e-05, -7.5e-05]
    orientation: [1.0, 1.9e-05, -0.000181, 8.0e-06]
    gripper_command: 0.0
    rest: [-0.013781, 0.387781, -0.003766, -2.351596, 0.003472, 2.741918, 0.762286]
    duration: 0.4
    spread: 0.00027
    instances: 50
    spreads: {world: 0.046095, start: 0.00027, kettle: 0.004077, hand: 0.059266}
  m25:
    primitive: m25
    frame: hand
    offset: [-0.005068, -0.000331, 0.125999]
    orientation: [1.0, -1.1e-05, 0.000411, -1.2e-05]
    gripper_command: 0.0
    rest: [0.026342, 0.540674, 0.009875, -1.284882, -0.005159, 1.823326, 0.821227]
    duration: 1.28
    spread: 0.001141
    instances: 50
    spreads: {world: 0.048114, start: 0.080513, kettle: 0.062238, hand: 0.001141}
  m26:
    primitive: m26
    frame: hand
    offset: [-0.003579, -0.000196, 0.067857]
    orientation: [1.0, -1.5e-05, 0.000271, -1.0e-06]
    gripper_command: 0.007111
    rest: [0.027341, 0.567299, 0.007807, -1.379863, -0.004093, 1.939869, 0.821128]
    duration: 0.76
    spread: 0.00099
    instances: 53
    spreads: {world: 0.048317, start: 0.001107, kettle: 0.064476, hand: 0.00099}
  m27:
    primitive: m27
    frame: start
    offset: [-0.002106, -0.00013, -0.000151]
    orientation: [1.0, -1.2e-05, 0.000296, -6.0e-06]
    gripper_command: 0.08
    rest: [0.028376, 0.573355, 0.006501, -1.393747, -0.003632, 1.956753, 0.820655]
    duration: 0.4
    spread: 0.000614
    instances: 50
    spreads: {world: 0.048182, start: 0.000614, kettle: 0.062139, hand: 0.001086}
  m28:
    primitive: m28
    frame: start
    offset: [-0.00035, 3.7e-05, 0.039525]
    orientation: [1.0, -1.8e-05, 0.000352, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028762, 0.5443, 0.006317, -1.325112, -0.00334, 1.870021, 0.820228]
    duration: 0.68
    spread: 0.000479
    instances: 50
    spreads: {world: 0.048045, start: 0.000479, teabag: 0.00415, cup: 0.001113, kettle: 0.062158, hand: 0.001372}
  m23:
    primitive: m23
    frame: cup
    offset: [0.000274, -0.0001, 0.001351]
    orientation: [1.0, -0.0, -0.000229, 5.0e-06]
    gripper_command: 0.075038
    rest: [-0.011142, 0.38395, -0.004853, -2.357966, 0.004548, 2.753861, 0.763235]
    duration: 0.64
    spread: 0.000297
    instances: 36
    spreads: {world: 0.044728, start: 0.000417, teabag: 0.004057, cup: 0.000297, kettle: 0.004094, hand: 0.060443}
  m16:
    primitive: m16
    frame: world
    offset: [0.489263, 0.162072, 0.278752]
    orientation: [0.973322, -0.000221, -0.001011, -0.22944]
    gripper_command: 0.0
    rest: [0.038443, -0.067254, 0.159962, -2.318067, 0.612485, 2.248586, 0.592187]
    duration: 0.64
    spread: 0.0
    instances: 1
    spreads: {world: 0.0, start: 0.0, teabag: 0.0, cup: 0.0, hand: 0.0}
  aff00/m00:
    primitive: m00
    frame: teabag
    offset: [0.000967, 3.5e-05, 0.027567]
    orientation: [1.0, -9.3e-05, -0.000314, 7.8e-05]
    gripper_command: 0.08
    rest: [-0.422014, 0.494692, -0.103167, -2.231021, 0.115887, 2.724253, 0.158333]
    duration: 1.7
    spread: 0.002649
    instances: 44
    spreads: {world: 0.026017, start: 0.025874, teabag: 0.002649, cup: 0.051263, kettle: 0.073188, hand: 0.063589}
  aff00/m21:
    primitive: m21
    frame: kettle
    offset: [0.004161, -0.217023, 0.051501]
    orientation: [1.0, -8.6e-05, -0.000136, 1.1e-05]
    gripper_command: 0.08
    rest: [-0.021736, 0.132263, -0.028213, -2.333764, 0.006206, 2.461781, 0.731024]
    duration: 1.08
    spread: 0.009084
    instances: 3
    spreads: {world: 0.010561, start: 0.010205, teabag: 0.013093, cup: 0.010466, kettle: 0.009084, hand: 0.010561}
  aff00/m22:
    primitive: m22
    frame: cup
    offset: [0.000227, 4.7e-05, 0.001308]
    orientation: [1.0, -3.0e-06, -0.000215, 9.0e-06]
    gripper_command: 0.08
    rest: [-0.024553, 0.384094, -0.008231, -2.357493, 0.007858, 2.741113, 0.73823]
    duration: 1.08
    spread: 0.000414
    instances: 28
    spreads: {world: 0.044336, start: 0.010152, teabag: 0.003933, cup: 0.000414, kettle: 0.003257, hand: 0.063384}
  aff01/m00:
    primitive: m00
    frame: start
    offset: [-0.023684, -0.294542, -0.359514]
    orientation: [1.0, -0.0001, -0.000362, 7.5e-05]
    gripper_command: 0.08
    rest: [-0.449233, 0.476318, -0.124955, -2.270376, 0.143777, 2.741813, 0.090854]
    duration: 1.54
    spread: 0.00248
    instances: 6
    spreads: {world: 0.002499, start: 0.00248, teabag: 0.002499, cup: 0.002499, kettle: 0.002499, hand: 0.002913}
  aff01/m01:
    primitive: m01
    frame: start
    offset: [-3.4e-05, -1.5e-05, -0.018194]
    orientation: [1.0, -9.5e-05, -0.000338, 9.5e-05]
    gripper_command: 0.08
    rest: [-0.473565, 0.537472, -0.064428, -2.232541, 0.087049, 2.767064, 0.170198]
    duration: 0.44
    spread: 0.000631
    instances: 50
    spreads: {world: 0.026051, start: 0.000631, teabag: 0.00255, cup: 0.048944, kettle: 0.070632, hand: 0.056447}
  aff02/m02:
    primitive: m02
    frame: start
    offset: [-8.7e-05, 0.000187, -0.001964]
    orientation: [1.0, -9.4e-05, -0.000296, 9.0e-05]
    gripper_command: 0.0
    rest: [-0.420095, 0.528187, -0.04404, -2.258371, 0.060511, 2.784834, 0.267035]
    duration: 0.52
    spread: 0.000193
    instances: 7
    spreads: {world: 0.035977, start: 0.000193, cup: 0.048996, kettle: 0.069258, hand: 0.073208}
  aff03/m03:
    primitive: m03
    frame: start
    offset: [0.001136, 0.006131, 0.131358]
    orientation: [1.0, -0.000132, -0.000209, 0.00011]
    gripper_command: 0.0
    rest: [-0.448398, 0.228126, -0.087959, -2.26879, 0.033815, 2.496079, 0.22212]
    duration: 0.86
    spread: 0.007241
    instances: 26
    spreads: {world: 0.0305, start: 0.007241, cup: 0.035111, kettle: 0.073828, hand: 0.05701}
  aff04/m04:
    primitive: m04
    frame: cup
    offset: [-0.000699, -0.002068, 0.112428]
    orientation: [1.0, -8.5e-05, -0.000145, 1.2e-05]
    gripper_command: 0.0
    rest: [-0.047043, 0.173021, 0.043388, -2.356508, -0.007573, 2.469731, 0.766795]
    duration: 0.72
    spread: 0.008169
    instances: 45
    spreads: {world: 0.041731, start: 0.049289, cup: 0.008169, kettle: 0.061579, hand: 0.067059}
  aff05/m05:
    primitive: m05
    frame: start
    offset: [0.000369, 0.002844, -0.029401]
    orientation: [1.0, -0.00011, -0.000152, 1.8e-05]
    gripper_command: 0.0
    rest: [-0.007712, 0.187378, 0.03669, -2.338196, -0.010639, 2.524897, 0.834582]
    duration: 0.48
    spread: 0.001593
    instances: 28
    spreads: {world: 0.047932, start: 0.001593, cup: 0.006065, kettle: 0.066422, hand: 0.071511}
  aff05/m09:
    primitive: m09
    frame: kettle
    offset: [1.8e-05, -0.000691, 0.014263]
    orientation: [1.0, 6.8e-05, -0.000251, -6.8e-05]
    gripper_command: 0.08
    rest: [0.258565, 0.130539, 0.20914, -2.468911, -0.050569, 2.594941, 1.295358]
    duration: 1.2
    spread: 0.00238
    instances: 25
    spreads: {world: 0.021678, start: 0.015649, teabag: 0.040973, cup: 0.030496, kettle: 0.00238, hand: 0.027971}
  aff05/m18:
    primitive: m18
    frame: cup
    offset: [-0.000149, 0.219612, 0.084771]
    orientation: [1.0, 5.6e-05, -0.000181, -7.6e-05]
    gripper_command: 0.030976
    rest: [0.287839, 0.261884, 0.13731, -2.248625, -0.059883, 2.505913, 1.259273]
    duration: 0.32
    spread: 0.000582
    instances: 8
    spreads: {world: 0.023311, start: 0.000615, teabag: 0.003872, cup: 0.000582, hand: 0.049529}
  aff05/m19:
    primitive: m19
    frame: kettle
    offset: [0.000665, -0.002266, 0.013414]
    orientation: [1.0, 7.4e-05, -0.000215, -8.3e-05]
    gripper_command: 0.08
    rest: [0.353942, 0.278777, 0.175643, -2.245435, -0.081689, 2.517877, 1.374577]
    duration: 1.12
    spread: 0.003598
    instances: 4
    spreads: {world: 0.003977, start: 0.010611, teabag: 0.004497, cup: 0.003963, kettle: 0.003598, hand: 0.003954}
  aff05/m20:
    primitive: m20
    frame: world
    offset: [0.475923, 0.233409, 0.139052]
    orientation: [1.0, 5.6e-05, -0.000208, -7.3e-05]
    gripper_command: 0.08
    rest: [0.292374, 0.245412, 0.164063, -2.293067, -0.06794, 2.535413, 1.289009]
    duration: 1.16
    spread: 0.003629
    instances: 6
    spreads: {world: 0.003629, start: 0.006908, teabag: 0.013613, cup: 0.003725, kettle: 0.003629, hand: 0.003629}
  aff05/m22:
    primitive: m22
    frame: cup
    offset: [0.000127, -8.1e-05, 0.00145]
    orientation: [1.0, 5.0e-06, -0.000231, -9.0e-06]
    gripper_command: 0.08
    rest: [0.031918, 0.387133, 0.004308, -2.352049, -0.004085, 2.738644, 0.826073]
    duration: 0.84
    spread: 0.0004
    instances: 14
    spreads: {world: 0.043597, start: 0.009206, teabag: 0.002611, cup: 0.0004, kettle: 0.003827, hand: 0.048606}
  aff06/m06:
    primitive: m06
    frame: start
    offset: [-7.0e-06, 7.3e-05, 0.000797]
    orientation: [1.0, -5.0e-06, -0.000163, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.023828, 0.189346, 0.004907, -2.3549, -0.002128, 2.533486, 0.768024]
    duration: 0.44
    spread: 0.00032
    instances: 37
    spreads: {world: 0.046691, start: 0.00032, cup: 0.006702, kettle: 0.057965, hand: 0.06243}
  aff07/m07:
    primitive: m07
    frame: start
    offset: [-0.000117, -1.5e-05, 0.030021]
    orientation: [1.0, -4.0e-06, -0.000145, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.01728, 0.110425, 0.000125, -2.348087, -6.0e-05, 2.462202, 0.765752]
    duration: 0.52
    spread: 0.000595
    instances: 49
    spreads: {world: 0.042574, start: 0.000595, teabag: 0.008561, cup: 0.006121, kettle: 0.054364, hand: 0.053178}
  aff07/m11:
    primitive: m11
    frame: start
    offset: [0.00107, -0.001122, 0.12391]
    orientation: [1.0, 0.000202, -0.000125, -3.2e-05]
    gripper_command: 0.0
    rest: [0.243115, -0.120123, 0.221237, -2.37892, 0.034318, 2.26976, 1.227708]
    duration: 1.14
    spread: 0.01267
    instances: 8
    spreads: {world: 0.019342, start: 0.01267, teabag: 0.040015, cup: 0.033091, hand: 0.026969}
  aff07/m18:
    primitive: m18
    frame: start
    offset: [0.000249, -0.002202, 0.114274]
    orientation: [1.0, 0.000178, -0.000105, -6.7e-05]
    gripper_command: 0.0
    rest: [0.272809, 0.036711, 0.177037, -2.213933, -0.008146, 2.262321, 1.234023]
    duration: 0.94
    spread: 0.007629
    instances: 4
    spreads: {world: 0.014094, start: 0.007629, teabag: 0.028067, cup: 0.015255, hand: 0.013338}
  aff07/m19:
    primitive: m19
    frame: start
    offset: [-0.000432, 0.000141, 0.049638]
    orientation: [1.0, 5.5e-05, -5.9e-05, -8.7e-05]
    gripper_command: 0.08
    rest: [0.318684, 0.34643, 0.097381, -1.95974, -0.044289, 2.304142, 1.225757]
    duration: 0.54
    spread: 0.000417
    instances: 4
    spreads: {world: 0.00051, start: 0.000417, teabag: 0.022214, cup: 0.000546, kettle: 0.003075, hand: 0.000616}
  aff07/m20:
    primitive: m20
    frame: start
    offset: [-6.0e-05, 9.5e-05, 0.049661]
    orientation: [1.0, 5.6e-05, -0.000128, -6.7e-05]
    gripper_command: 0.08
    rest: [0.252223, 0.16942, 0.130376, -2.221553, -0.033792, 2.388805, 1.190964]
    duration: 0.46
    spread: 0.00054
    instances: 34
    spreads: {world: 0.036022, start: 0.00054, teabag: 0.004116, cup: 0.000612, kettle: 0.002919, hand: 0.053441}
  aff07/m25:
    primitive: m25
    frame: hand
    offset: [-0.005147, -0.000671, 0.125839]
    orientation: [1.0, -1.5e-05, 0.000429, -2.9e-05]
    gripper_command: 0.0
    rest: [0.086511, 0.569614, 0.034301, -1.262257, -0.018182, 1.83338, 0.909296]
    duration: 1.16
    spread: 0.001313
    instances: 22
    spreads: {world: 0.040243, start: 0.109673, kettle: 0.068686, hand: 0.001313}
  aff08/m08:
    primitive: m08
    frame: kettle
    offset: [-3.7e-05, -0.001996, 0.134581]
    orientation: [1.0, 0.00017, -0.000113, -4.5e-05]
    gripper_command: 0.08
    rest: [0.226114, -0.092432, 0.247091, -2.356577, 0.031679, 2.258527, 1.245844]
    duration: 1.08
    spread: 0.015895
    instances: 50
    spreads: {world: 0.034253, start: 0.050091, teabag: 0.073113, cup: 0.050876, kettle: 0.015895, hand: 0.050395}
  aff09/m10:
    primitive: m10
    frame: start
    offset: [-0.00033, 0.000121, -0.001694]
    orientation: [1.0, 0.000132, -0.000231, -6.7e-05]
    gripper_command: 0.0
    rest: [0.281258, 0.145141, 0.187665, -2.450696, -0.052837, 2.592173, 1.273928]
    duration: 0.52
    spread: 0.000179
    instances: 5
    spreads: {world: 0.02688, start: 0.000179, teabag: 0.029693, cup: 0.028994, hand: 0.031891}
  aff10/m11:
    primitive: m11
    frame: start
    offset: [0.001965, -0.002973, 0.118375]
    orientation: [1.0, 0.000199, -0.000131, -2.7e-05]
    gripper_command: 0.0
    rest: [0.235376, -0.110632, 0.21736, -2.393972, 0.030792, 2.284223, 1.212431]
    duration: 0.98
    spread: 0.01285
    instances: 6
    spreads: {world: 0.01908, start: 0.01285, teabag: 0.020971, cup: 0.021451, hand: 0.022328}
  aff10/m20:
    primitive: m20
    frame: cup
    offset: [-0.000323, 0.219031, 0.134269]
    orientation: [1.0, 4.2e-05, -0.000124, -6.6e-05]
    gripper_command: 0.08
    rest: [0.244397, 0.188612, 0.12425, -2.196753, -0.033715, 2.382346, 1.160435]
    duration: 0.32
    spread: 0.000828
    instances: 3
    spreads: {world: 0.058543, start: 0.001244, teabag: 0.003351, cup: 0.000828, hand: 0.056504}
  aff11/m12:
    primitive: m12
    frame: cup
    offset: [-0.000375, 0.109601, 0.127758]
    orientation: [1.0, 0.000113, -0.000103, -4.6e-05]
    gripper_command: 0.0
    rest: [0.103458, 0.109439, 0.084298, -2.329327, -0.013774, 2.43503, 0.980316]
    duration: 1.0
    spread: 0.004852
    instances: 32
    spreads: {world: 0.043366, start: 0.062625, teabag: 0.008355, cup: 0.004852, hand: 0.058543}
  aff11/m21:
    primitive: m21
    frame: start
    offset: [-0.000776, -0.217175, -0.007137]
    orientation: [1.0, -9.1e-05, -0.000129, 3.0e-06]
    gripper_command: 0.08
    rest: [0.007881, 0.095323, -0.013688, -2.355461, 0.000431, 2.426542, 0.775342]
    duration: 1.04
    spread: 0.012466
    instances: 41
    spreads: {world: 0.043808, start: 0.012466, teabag: 0.017475, cup: 0.01253, kettle: 0.015219, hand: 0.059181}
  aff12/m17:
    primitive: m17
    frame: cup
    offset: [-7.9e-05, 0.2195, 0.088245]
    orientation: [0.99999, 0.000117, -0.000188, -0.00441]
    gripper_command: 0.0
    rest: [0.270884, 0.258407, 0.153495, -2.241887, -0.052981, 2.499403, 1.272803]
    duration: 1.24
    spread: 0.001102
    instances: 29
    spreads: {world: 0.028591, start: 0.005611, teabag: 0.003632, cup: 0.001102, hand: 0.026875}
  aff12/m23:
    primitive: m23
    frame: cup
    offset: [0.00028, 3.0e-06, 0.001164]
    orientation: [1.0, -5.0e-06, -0.000232, 7.0e-06]
    gripper_command: 0.072727
    rest: [-0.015146, 0.383979, -0.004917, -2.35804, 0.004604, 2.74153, 0.761355]
    duration: 0.64
    spread: 0.00032
    instances: 3
    spreads: {world: 0.018339, start: 0.000399, teabag: 0.001695, cup: 0.00032, kettle: 0.002466, hand: 0.037175}
  aff13/m13:
    primitive: m13
    frame: start
    offset: [-5.3e-05, -0.124475, 0.072531]
    orientation: [-0.795105, 1.0e-06, 6.0e-06, 0.606472]
    gripper_command: 0.0
    rest: [-0.323385, 0.304082, -0.106373, -2.091026, 1.104174, 1.497679, -0.131136]
    duration: 2.24
    spread: 0.003437
    instances: 30
    spreads: {world: 0.027315, start: 0.003437, teabag: 0.006841, cup: 0.005708, hand: 0.040552}
  aff14/m14:
    primitive: m14
    frame: start
    offset: [-0.000723, 7.4e-05, 0.001888]
    orientation: [-0.795135, 0.000101, 0.00013, 0.606433]
    gripper_command: 0.0
    rest: [-0.409456, 0.335909, -0.037112, -2.049609, 1.072877, 1.485667, -0.117901]
    duration: 0.96
    spread: 0.00093
    instances: 42
    spreads: {world: 0.036374, start: 0.00093, teabag: 0.008982, cup: 0.005574, hand: 0.065534}
  aff15/m11:
    primitive: m11
    frame: start
    offset: [0.001456, -0.002063, 0.130099]
    orientation: [1.0, 0.000231, -0.00013, -3.6e-05]
    gripper_command: 0.0
    rest: [0.313184, -0.106532, 0.272246, -2.355911, 0.036673, 2.252101, 1.349622]
    duration: 0.84
    spread: 0.002883
    instances: 3
    spreads: {world: 0.005255, start: 0.002883, teabag: 0.065677, cup: 0.0053, hand: 0.007795}
  aff15/m15:
    primitive: m15
    frame: start
    offset: [-0.00012, 0.001626, 0.097786]
    orientation: [0.876639, -0.000158, -0.000367, -0.481149]
    gripper_command: 0.0
    rest: [-0.306438, 0.059145, -0.062106, -2.039379, 0.907443, 1.603712, 0.15795]
    duration: 0.72
    spread: 0.001197
    instances: 50
    spreads: {world: 0.040198, start: 0.001197, teabag: 0.008493, cup: 0.005566, hand: 0.05944}
  aff17/m20:
    primitive: m20
    frame: cup
    offset: [-0.00013, 0.219194, 0.134523]
    orientation: [1.0, 7.3e-05, -0.000141, -7.8e-05]
    gripper_command: 0.08
    rest: [0.317725, 0.187787, 0.15143, -2.196979, -0.041999, 2.38189, 1.224919]
    duration: 0.56
    spread: 0.000845
    instances: 3
    spreads: {world: 0.036272, start: 0.000946, teabag: 0.002906, cup: 0.000845, kettle: 0.006712, hand: 0.026117}
  aff18/m24:
    primitive: m24
    frame: start
    offset: [2.4e-05, 7.0e-06, -5.1e-05]
    orientation: [1.0, 2.3e-05, -0.000187, 1.2e-05]
    gripper_command: 0.0
    rest: [-0.016767, 0.391452, -0.004059, -2.344705, 0.003783, 2.735617, 0.761705]
    duration: 0.38
    spread: 0.000217
    instances: 26
    spreads: {world: 0.038336, start: 0.000217, kettle: 0.003178, hand: 0.059021}
  aff19/m05:
    primitive: m05
    frame: start
    offset: [8.8e-05, 1.1e-05, 0.003052]
    orientation: [1.0, -2.0e-06, -0.000204, 2.0e-06]
    gripper_command: 0.0
    rest: [-0.01198, 0.383938, -0.002227, -2.34547, 0.002163, 2.655804, 0.769308]
    duration: 0.28
    spread: 0.000768
    instances: 21
    spreads: {world: 0.046654, start: 0.000768, kettle: 0.00423, hand: 0.060862}
  aff20/m26:
    primitive: m26
    frame: hand
    offset: [-0.004184, -4.0e-05, 0.067858]
    orientation: [1.0, -8.0e-06, 0.000312, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.002839, 0.633996, -0.000732, -1.295621, 0.000388, 1.907326, 0.781822]
    duration: 0.6
    spread: 0.0012
    instances: 3
    spreads: {world: 0.03001, start: 0.001532, kettle: 0.041316, hand: 0.0012}
  aff21/m26:
    primitive: m26
    frame: hand
    offset: [-0.003515, -7.5e-05, 0.067872]
    orientation: [1.0, -1.7e-05, 0.000221, 2.0e-06]
    gripper_command: 0.007259
    rest: [0.019581, 0.541051, 0.004707, -1.460233, -0.002697, 2.010198, 0.810292]
    duration: 0.64
    spread: 0.000414
    instances: 12
    spreads: {world: 0.044997, start: 0.001341, kettle: 0.041523, hand: 0.000414}
  aff22/m27:
    primitive: m27
    frame: start
    offset: [-0.001863, -8.9e-05, -0.000166]
    orientation: [1.0, -1.0e-05, 0.000273, -9.0e-06]
    gripper_command: 0.08
    rest: [0.028473, 0.573366, 0.007831, -1.400723, -0.004041, 1.956716, 0.821431]
    duration: 0.38
    spread: 0.000471
    instances: 20
    spreads: {world: 0.048327, start: 0.000471, kettle: 0.060422, hand: 0.001043}
  aff23/m11:
    primitive: m11
    frame: start
    offset: [0.00181, -0.002805, 0.127785]
    orientation: [1.0, 0.000251, -0.000149, -3.6e-05]
    gripper_command: 0.0
    rest: [0.274056, -0.077369, 0.225345, -2.333258, 0.023568, 2.25106, 1.280694]
    duration: 1.06
    spread: 0.00662
    instances: 4
    spreads: {world: 0.024024, start: 0.00662, teabag: 0.053373, cup: 0.029476, hand: 0.028567}
  aff23/m28:
    primitive: m28
    frame: start
    offset: [-0.000356, 3.5e-05, 0.039535]
    orientation: [1.0, -1.8e-05, 0.000362, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028728, 0.527731, 0.005513, -1.318765, -0.003252, 1.858943, 0.820153]
    duration: 0.68
    spread: 0.000498
    instances: 49
    spreads: {world: 0.048148, start: 0.000498, teabag: 0.004064, cup: 0.00109, kettle: 0.063551, hand: 0.001395}
  aff24/m02:
    primitive: m02
    frame: start
    offset: [-8.6e-05, -8.9e-05, -0.001961]
    orientation: [1.0, -9.6e-05, -0.000318, 9.8e-05]
    gripper_command: 0.0
    rest: [-0.515531, 0.546963, -0.042849, -2.218029, 0.056472, 2.764035, 0.182858]
    duration: 0.48
    spread: 0.00049
    instances: 11
    spreads: {world: 0.024419, start: 0.00049, cup: 0.036804, kettle: 0.078182, hand: 0.025}
  aff25/m03:
    primitive: m03
    frame: start
    offset: [0.000723, 0.004491, 0.139888]
    orientation: [1.0, -0.000187, -0.000201, 0.000129]
    gripper_command: 0.0
    rest: [-0.460643, 0.228183, -0.09044, -2.249939, 0.033219, 2.476662, 0.21207]
    duration: 0.72
    spread: 0.00476
    instances: 6
    spreads: {world: 0.026226, start: 0.00476, cup: 0.04247, kettle: 0.05023, hand: 0.058212}
  aff26/m06:
    primitive: m06
    frame: start
    offset: [0.000225, 2.1e-05, 0.001059]
    orientation: [1.0, -6.0e-06, -0.00019, -3.0e-06]
    gripper_command: 0.08
    rest: [0.003681, 0.132097, 0.026227, -2.433587, -0.005903, 2.565303, 0.820093]
    duration: 0.52
    spread: 0.000139
    instances: 3
    spreads: {world: 0.019983, start: 0.000139, cup: 0.004876, kettle: 0.020519, hand: 0.01726}
  aff27/m10:
    primitive: m10
    frame: start
    offset: [2.1e-05, -0.0001, -0.002157]
    orientation: [1.0, 0.000212, -0.000282, -6.7e-05]
    gripper_command: 0.0
    rest: [0.332749, 0.155358, 0.205078, -2.439545, -0.066814, 2.5891, 1.361914]
    duration: 0.52
    spread: 0.000332
    instances: 5
    spreads: {world: 0.024757, start: 0.000332, teabag: 0.061152, cup: 0.053385, kettle: 0.001979, hand: 0.030896}
  aff28/m11:
    primitive: m11
    frame: start
    offset: [0.002894, -0.003938, 0.123187]
    orientation: [1.0, 0.000243, -0.00013, -1.3e-05]
    gripper_command: 0.0
    rest: [0.246401, -0.103259, 0.219527, -2.361991, 0.030005, 2.274191, 1.236506]
    duration: 1.04
    spread: 0.004586
    instances: 3
    spreads: {world: 0.029962, start: 0.004586, teabag: 0.023516, cup: 0.022205, hand: 0.022763}
  aff29/m05:
    primitive: m05
    frame: start
    offset: [0.001452, 0.006947, -0.029463]
    orientation: [1.0, -0.000108, -0.000176, 2.4e-05]
    gripper_command: 0.0
    rest: [-0.045623, 0.158138, 0.016923, -2.426087, -0.005904, 2.549814, 0.760769]
    duration: 0.52
    spread: 0.000971
    instances: 5
    spreads: {world: 0.014045, start: 0.000971, cup: 0.004809, kettle: 0.014019, hand: 0.012263}
  aff29/m09:
    primitive: m09
    frame: kettle
    offset: [0.000558, -0.000366, 0.014166]
    orientation: [1.0, 8.0e-05, -0.00025, -7.2e-05]
    gripper_command: 0.08
    rest: [0.281907, 0.141248, 0.220419, -2.450476, -0.053096, 2.58441, 1.354247]
    duration: 1.24
    spread: 0.003162
    instances: 9
    spreads: {world: 0.02317, start: 0.01473, teabag: 0.070208, cup: 0.067432, kettle: 0.003162, hand: 0.032511}
  aff29/m12:
    primitive: m12
    frame: cup
    offset: [-0.001671, 0.111538, 0.126468]
    orientation: [1.0, 7.5e-05, -5.5e-05, -9.7e-05]
    gripper_command: 0.0
    rest: [0.115251, 0.230016, 0.083187, -2.158967, -0.021336, 2.387259, 0.994256]
    duration: 1.12
    spread: 0.003175
    instances: 18
    spreads: {world: 0.04178, start: 0.065195, teabag: 0.010274, cup: 0.003175, hand: 0.067206}
  aff29/m17:
    primitive: m17
    frame: cup
    offset: [-0.000412, 0.21935, 0.085541]
    orientation: [1.0, 0.000119, -0.000118, -0.000876]
    gripper_command: 0.0
    rest: [0.326952, 0.42414, 0.08525, -1.978295, -0.050086, 2.404489, 1.220118]
    duration: 1.52
    spread: 0.000457
    instances: 3
    spreads: {world: 0.002298, start: 0.003619, teabag: 0.00333, cup: 0.000457, hand: 0.002705}
  aff29/m19:
    primitive: m19
    frame: kettle
    offset: [0.000157, -0.001652, 0.013569]
    orientation: [1.0, 6.7e-05, -0.000175, -7.9e-05]
    gripper_command: 0.08
    rest: [0.308332, 0.316523, 0.134887, -2.183393, -0.070119, 2.495929, 1.277383]
    duration: 1.26
    spread: 0.00281
    instances: 6
    spreads: {world: 0.006923, start: 0.009757, teabag: 0.040611, cup: 0.007025, kettle: 0.00281, hand: 0.006925}
  aff29/m26:
    primitive: m26
    frame: start
    offset: [0.000522, 0.000119, -0.058361]
    orientation: [1.0, -1.1e-05, 0.000263, -3.0e-05]
    gripper_command: 0.007729
    rest: [0.094673, 0.595165, 0.024457, -1.389378, -0.014733, 1.981134, 0.907414]
    duration: 0.76
    spread: 0.000796
    instances: 17
    spreads: {world: 0.019488, start: 0.000796, kettle: 0.050372, hand: 0.000971}
  aff30/m05:
    primitive: m05
    frame: start
    offset: [-4.6e-05, 0.000167, -0.001022]
    orientation: [1.0, 2.7e-05, -8.7e-05, -3.7e-05]
    gripper_command: 0.0
    rest: [0.096142, 0.254056, 0.048251, -2.175285, -0.014293, 2.437098, 0.945265]
    duration: 0.28
    spread: 0.000434
    instances: 3
    spreads: {world: 0.049721, start: 0.000434, teabag: 0.005792, cup: 0.00276, hand: 0.052127}
  aff30/m12:
    primitive: m12
    frame: start
    offset: [-2.0e-05, 6.0e-06, -0.001159]
    orientation: [0.999999, 5.3e-05, -2.6e-05, -0.00105]
    gripper_command: 0.0
    rest: [0.12408, 0.079602, 0.103828, -2.370638, -0.007675, 2.449845, 1.020575]
    duration: 0.36
    spread: 0.000307
    instances: 6
    spreads: {world: 0.019127, start: 0.000307, teabag: 0.011692, cup: 0.00315, hand: 0.029763}
  aff30/m18:
    primitive: m18
    frame: start
    offset: [0.000374, -5.6e-05, -0.002915]
    orientation: [1.0, 4.8e-05, -6.7e-05, -0.000709]
    gripper_command: 0.016162
    rest: [0.180781, 0.263995, 0.083629, -2.121449, -0.036093, 2.398508, 1.093066]
    duration: 0.4
    spread: 0.000667
    instances: 6
    spreads: {world: 0.078277, start: 0.000667, teabag: 0.065499, cup: 0.058499, hand: 0.07612}
  aff32/m19:
    primitive: m19
    frame: start
    offset: [3.4e-05, -8.2e-05, -1.9e-05]
    orientation: [1.0, 5.2e-05, -0.000167, -6.6e-05]
    gripper_command: 0.08
    rest: [0.250357, 0.265926, 0.117079, -2.2402, -0.053013, 2.503352, 1.194987]
    duration: 0.28
    spread: 0.00017
    instances: 9
    spreads: {world: 0.020261, start: 0.00017, teabag: 0.004078, cup: 0.000549, hand: 0.06798}
  aff33/m21:
    primitive: m21
    frame: cup
    offset: [0.002608, 0.002573, 0.130165]
    orientation: [1.0, -8.4e-05, -0.000114, 1.1e-05]
    gripper_command: 0.08
    rest: [-0.003885, 0.128401, -0.020393, -2.283201, 0.003504, 2.425011, 0.757689]
    duration: 1.1
    spread: 0.009127
    instances: 4
    spreads: {world: 0.041975, start: 0.00947, teabag: 0.010937, cup: 0.009127, kettle: 0.017486, hand: 0.04825}
  aff34/m05:
    primitive: m05
    frame: start
    offset: [0.000554, -0.000168, 0.001748]
    orientation: [1.0, -2.0e-06, -0.000201, 5.0e-06]
    gripper_command: 0.0
    rest: [-0.016841, 0.380481, -0.003871, -2.356872, 0.003526, 2.736929, 0.76164]
    duration: 0.32
    spread: 0.000304
    instances: 3
    spreads: {world: 0.018134, start: 0.000304, kettle: 0.012137, hand: 0.045339}
  aff36/m23:
    primitive: m23
    frame: start
    offset: [-0.000201, 4.7e-05, 0.000124]
    orientation: [1.0, 1.3e-05, -0.000164, 0.0]
    gripper_command: 0.0768
    rest: [-0.010792, 0.479763, -0.003987, -2.179628, 0.003956, 2.65908, 0.767531]
    duration: 0.64
    spread: 0.000232
    instances: 3
    spreads: {world: 0.033841, start: 0.000232, kettle: 0.003507, hand: 0.054674}
  aff37/m10:
    primitive: m10
    frame: start
    offset: [-0.000118, 3.5e-05, -0.00238]
    orientation: [1.0, 0.00024, -0.000235, -5.4e-05]
    gripper_command: 0.0
    rest: [0.276052, 0.14955, 0.194144, -2.44483, -0.054346, 2.590581, 1.2714]
    duration: 0.56
    spread: 0.000326
    instances: 3
    spreads: {world: 0.027598, start: 0.000326, teabag: 0.02146, cup: 0.020702, kettle: 0.00079, hand: 0.020725}
  aff37/m22:
    primitive: m22
    frame: cup
    offset: [0.002357, -0.000525, 0.009083]
    orientation: [0.999996, 0.000255, 0.002803, 0.000494]
    gripper_command: 0.08
    rest: [-0.007513, 0.356069, -0.010809, -2.35606, 0.008182, 2.687735, 0.760594]
    duration: 0.92
    spread: 0.008525
    instances: 3
    spreads: {world: 0.046872, start: 0.012038, teabag: 0.010514, cup: 0.008525, kettle: 0.030909, hand: 0.063352}
  aff38/m11:
    primitive: m11
    frame: hand
    offset: [-0.270049, 0.184088, 0.047796]
    orientation: [1.0, 0.000227, -0.000144, -4.4e-05]
    gripper_command: 0.0
    rest: [0.264698, -0.075659, 0.220072, -2.343241, 0.021148, 2.294052, 1.255489]
    duration: 1.02
    spread: 0.008637
    instances: 4
    spreads: {world: 0.030131, start: 0.009121, teabag: 0.037541, cup: 0.028034, hand: 0.008637}
  aff39/m18:
    primitive: m18
    frame: cup
    offset: [8.9e-05, 0.219186, 0.085208]
    orientation: [1.0, 6.1e-05, -0.000169, -7.1e-05]
    gripper_command: 0.08
    rest: [0.258443, 0.264809, 0.121118, -2.239285, -0.054406, 2.501311, 1.228656]
    duration: 0.56
    spread: 0.000623
    instances: 7
    spreads: {world: 0.036537, start: 0.000969, teabag: 0.006816, cup: 0.000623, hand: 0.051286}
  aff40/m12:
    primitive: m12
    frame: start
    offset: [-3.5e-05, 0.000156, -0.001521]
    orientation: [0.999999, 0.000107, 6.0e-06, -0.001174]
    gripper_command: 0.0
    rest: [0.147977, 0.079337, 0.12018, -2.371146, -0.012109, 2.450545, 1.062611]
    duration: 0.4
    spread: 0.000274
    instances: 4
    spreads: {world: 0.00656, start: 0.000274, teabag: 0.004228, cup: 0.002276, hand: 0.016134}
  aff40/m23:
    primitive: m23
    frame: cup
    offset: [0.000268, -0.00012, 0.001312]
    orientation: [1.0, -7.0e-06, -0.000213, 1.2e-05]
    gripper_command: 0.073846
    rest: [-0.030295, 0.38757, -0.008689, -2.351332, 0.008364, 2.738466, 0.736914]
    duration: 0.68
    spread: 0.000189
    instances: 6
    spreads: {world: 0.020751, start: 0.000259, teabag: 0.002007, cup: 0.000189, kettle: 0.002872, hand: 0.0701}
  aff41/m25:
    primitive: m25
    frame: hand
    offset: [-0.004684, -0.000323, 0.126232]
    orientation: [1.0, -7.0e-06, 0.000361, -2.0e-06]
    gripper_command: 0.0
    rest: [0.021493, 0.509433, 0.009127, -1.319681, -0.004467, 1.81015, 0.816073]
    duration: 1.28
    spread: 0.001023
    instances: 16
    spreads: {world: 0.047646, start: 0.046906, kettle: 0.052234, hand: 0.001023}
  aff42/m04:
    primitive: m04
    frame: cup
    offset: [0.001199, -0.002797, 0.102724]
    orientation: [1.0, -0.000109, -0.000159, 2.1e-05]
    gripper_command: 0.0
    rest: [-0.053975, 0.122192, 0.025301, -2.389471, -0.002998, 2.511185, 0.740561]
    duration: 0.86
    spread: 0.013679
    instances: 4
    spreads: {world: 0.022323, start: 0.040684, cup: 0.013679, kettle: 0.033531, hand: 0.064914}
  aff42/m26:
    primitive: m26
    frame: hand
    offset: [-0.004963, -0.000255, 0.067607]
    orientation: [1.0, -2.2e-05, 0.00037, 3.0e-06]
    gripper_command: 0.007111
    rest: [0.028943, 0.630942, 0.005496, -1.271258, -0.003464, 1.90293, 0.819896]
    duration: 0.8
    spread: 0.000872
    instances: 5
    spreads: {world: 0.039552, start: 0.001119, kettle: 0.028557, hand: 0.000872}
  aff43/m27:
    primitive: m27
    frame: start
    offset: [-0.002165, -8.2e-05, -6.4e-05]
    orientation: [1.0, -2.2e-05, 0.000295, 5.0e-06]
    gripper_command: 0.08
    rest: [0.019995, 0.558902, 0.004507, -1.391077, -0.002569, 1.970478, 0.81034]
    duration: 0.44
    spread: 0.000659
    instances: 17
    spreads: {world: 0.040957, start: 0.000659, kettle: 0.042744, hand: 0.00117}
  aff44/m02:
    primitive: m02
    frame: start
    offset: [-0.00013, 0.000121, -0.001514]
    orientation: [1.0, -7.3e-05, -0.000293, 8.2e-05]
    gripper_command: 0.0
    rest: [-0.351893, 0.528621, -0.031536, -2.255909, 0.044334, 2.783505, 0.366461]
    duration: 0.56
    spread: 0.000273
    instances: 3
    spreads: {world: 0.00219, start: 0.000273, teabag: 0.000659, cup: 0.00219, kettle: 0.002435, hand: 0.00219}
  aff45/m03:
    primitive: m03
    frame: start
    offset: [0.001228, 0.005709, 0.131378]
    orientation: [1.0, -8.5e-05, -0.000204, 8.9e-05]
    gripper_command: 0.0
    rest: [-0.444897, 0.230165, -0.08442, -2.282107, 0.033138, 2.496567, 0.222275]
    duration: 0.78
    spread: 0.004863
    instances: 10
    spreads: {world: 0.037135, start: 0.004863, cup: 0.066632, kettle: 0.073983, hand: 0.064231}
  aff45/m26:
    primitive: m26
    frame: hand
    offset: [-0.003223, -0.00027, 0.067903]
    orientation: [1.0, -1.9e-05, 0.000263, -6.0e-06]
    gripper_command: 0.0
    rest: [0.027309, 0.555594, 0.008803, -1.418858, -0.004593, 1.930349, 0.821448]
    duration: 0.72
    spread: 0.000641
    instances: 13
    spreads: {world: 0.032433, start: 0.000838, kettle: 0.049694, hand: 0.000641}
  aff46/m10:
    primitive: m10
    frame: start
    offset: [-8.3e-05, 0.00022, -0.002527]
    orientation: [1.0, 0.000185, -0.000276, -6.8e-05]
    gripper_command: 0.0
    rest: [0.269615, 0.138108, 0.19849, -2.461511, -0.050506, 2.595267, 1.288615]
    duration: 0.56
    spread: 0.000428
    instances: 4
    spreads: {world: 0.015194, start: 0.000428, teabag: 0.024723, cup: 0.022168, hand: 0.021326}
  aff47/m12:
    primitive: m12
    frame: cup
    offset: [0.002224, 0.108115, 0.12654]
    orientation: [1.0, 0.000136, -7.7e-05, -6.1e-05]
    gripper_command: 0.0
    rest: [0.105164, 0.114936, 0.084425, -2.322017, -0.015903, 2.435812, 0.983243]
    duration: 1.26
    spread: 0.002436
    instances: 8
    spreads: {world: 0.034418, start: 0.043197, teabag: 0.005558, cup: 0.002436, hand: 0.072307}
  aff47/m17:
    primitive: m17
    frame: cup
    offset: [-0.000286, 0.21951, 0.087959]
    orientation: [0.999991, 0.000101, -0.000171, -0.004199]
    gripper_command: 0.0
    rest: [0.235013, 0.264012, 0.126538, -2.242024, -0.042074, 2.498612, 1.177865]
    duration: 1.36
    spread: 0.001068
    instances: 17
    spreads: {world: 0.020864, start: 0.005789, teabag: 0.006942, cup: 0.001068, hand: 0.054507}
  aff48/m18:
    primitive: m18
    frame: cup
    offset: [0.000104, 0.219566, 0.085171]
    orientation: [1.0, 5.6e-05, -0.000179, -7.3e-05]
    gripper_command: 0.032323
    rest: [0.255766, 0.264816, 0.131503, -2.239967, -0.054376, 2.502842, 1.210763]
    duration: 0.34
    spread: 0.000486
    instances: 10
    spreads: {world: 0.011682, start: 0.00107, teabag: 0.0061, cup: 0.000486, hand: 0.061204}
  aff50/m27:
    primitive: m27
    frame: start
    offset: [-0.003158, -0.000108, -0.000331]
    orientation: [1.0, -1.8e-05, 0.000323, 4.0e-06]
    gripper_command: 0.08
    rest: [0.012533, 0.569817, 0.003054, -1.35015, -0.001572, 1.926814, 0.801223]
    duration: 0.6
    spread: 0.000781
    instances: 4
    spreads: {world: 0.040659, start: 0.000781, kettle: 0.044958, hand: 0.00099}
  aff51/m06:
    primitive: m06
    frame: start
    offset: [8.1e-05, 2.6e-05, 0.000344]
    orientation: [1.0, -2.0e-06, -0.00016, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.024685, 0.171272, 0.009371, -2.356631, -0.002, 2.527585, 0.763684]
    duration: 0.28
    spread: 0.000182
    instances: 7
    spreads: {world: 0.047427, start: 0.000182, cup: 0.0065, kettle: 0.040889, hand: 0.065305}
  aff52/m10:
    primitive: m10
    frame: start
    offset: [-2.8e-05, -0.000233, -0.001403]
    orientation: [1.0, 0.000128, -0.000242, -7.2e-05]
    gripper_command: 0.0
    rest: [0.291532, 0.144881, 0.187638, -2.450877, -0.050961, 2.592296, 1.281293]
    duration: 0.56
    spread: 0.000366
    instances: 9
    spreads: {world: 0.038766, start: 0.000366, teabag: 0.064567, cup: 0.06797, hand: 0.040234}
  aff53/m18:
    primitive: m18
    frame: start
    offset: [3.6e-05, 0.000162, -0.000402]
    orientation: [1.0, 4.9e-05, -0.000121, -6.8e-05]
    gripper_command: 0.08
    rest: [0.283124, 0.388403, 0.10176, -2.045221, -0.051715, 2.431757, 1.230045]
    duration: 0.48
    spread: 0.000421
    instances: 9
    spreads: {world: 0.040201, start: 0.000421, teabag: 0.001514, cup: 0.000568, hand: 0.085439}
  aff53/m19:
    primitive: m19
    frame: start
    offset: [4.6e-05, 0.000158, 1.1e-05]
    orientation: [1.0, 5.5e-05, -0.000191, -7.2e-05]
    gripper_command: 0.08
    rest: [0.301587, 0.255301, 0.148327, -2.256441, -0.063189, 2.509723, 1.285871]
    duration: 0.28
    spread: 7.1e-05
    instances: 3
    spreads: {world: 0.000984, start: 7.1e-05, teabag: 0.004249, cup: 0.000467, hand: 0.001276}
  aff54/m23:
    primitive: m23
    frame: cup
    offset: [0.000266, -6.0e-05, 0.001341]
    orientation: [1.0, -1.0e-06, -0.00025, 4.0e-06]
    gripper_command: 0.075038
    rest: [0.009952, 0.353931, 0.000733, -2.414997, -0.000567, 2.76798, 0.796907]
    duration: 0.6
    spread: 0.000212
    instances: 14
    spreads: {world: 0.02645, start: 0.000236, teabag: 0.003412, cup: 0.000212, kettle: 0.002684, hand: 0.048498}
  aff57/m02:
    primitive: m02
    frame: start
    offset: [0.000299, -0.000122, -0.002437]
    orientation: [1.0, -0.000111, -0.000368, 9.4e-05]
    gripper_command: 0.0
    rest: [-0.531991, 0.530196, -0.049757, -2.252915, 0.069568, 2.78124, 0.148203]
    duration: 0.52
    spread: 0.00056
    instances: 3
    spreads: {world: 0.002731, start: 0.00056, cup: 0.002731, kettle: 0.002726, hand: 0.003002}
  aff59/m14:
    primitive: m14
    frame: start
    offset: [-0.000264, -0.000538, 0.00094]
    orientation: [-0.792449, 9.9e-05, 0.000154, 0.609939]
    gripper_command: 0.0
    rest: [-0.366147, 0.322825, 0.06199, -2.060879, 1.149599, 1.564295, -0.079431]
    duration: 0.88
    spread: 0.000662
    instances: 4
    spreads: {world: 0.004726, start: 0.000662, teabag: 0.005099, cup: 0.003052, hand: 0.004764}
  aff60/m20:
    primitive: m20
    frame: start
    offset: [1.0e-06, -4.7e-05, 0.049703]
    orientation: [1.0, 6.4e-05, -8.0e-05, -7.4e-05]
    gripper_command: 0.08
    rest: [0.292431, 0.30042, 0.116558, -2.027872, -0.038254, 2.326575, 1.266971]
    duration: 0.52
    spread: 0.000556
    instances: 5
    spreads: {world: 0.036501, start: 0.000556, teabag: 0.002435, cup: 0.000557, kettle: 0.003558, hand: 0.075419}
  aff63/m04:
    primitive: m04
    frame: start
    offset: [5.5e-05, -8.0e-05, 0.09459]
    orientation: [1.0, -1.1e-05, -0.000149, 1.3e-05]
    gripper_command: 0.0
    rest: [-0.040518, 0.226322, -0.010308, -2.354484, 0.004124, 2.51752, 0.731872]
    duration: 0.92
    spread: 0.02162
    instances: 5
    spreads: {world: 0.030222, start: 0.02162, kettle: 0.026381, hand: 0.067202}
  aff63/m05:
    primitive: m05
    frame: start
    offset: [-2.0e-06, 0.000125, 0.003365]
    orientation: [1.0, -1.0e-06, -0.000161, 8.0e-06]
    gripper_command: 0.0
    rest: [-0.020396, 0.409004, -0.004583, -2.296906, 0.001917, 2.667171, 0.757055]
    duration: 0.3
    spread: 0.001075
    instances: 4
    spreads: {world: 0.052065, start: 0.001075, kettle: 0.023808, hand: 0.088184}
  aff65/m11:
    primitive: m11
    frame: start
    offset: [0.001015, -0.001974, 0.135128]
    orientation: [1.0, 0.000239, -0.000124, -2.7e-05]
    gripper_command: 0.0
    rest: [0.290103, -0.139198, 0.253785, -2.352765, 0.041743, 2.226083, 1.298627]
    duration: 0.94
    spread: 0.004833
    instances: 6
    spreads: {world: 0.022979, start: 0.004833, teabag: 0.044313, cup: 0.044719, hand: 0.029593}
  aff67/m02:
    primitive: m02
    frame: start
    offset: [-0.000143, -0.000214, -0.002686]
    orientation: [1.0, -0.000103, -0.000326, 0.000101]
    gripper_command: 0.0
    rest: [-0.492082, 0.540628, -0.044029, -2.23309, 0.059142, 2.772454, 0.201122]
    duration: 0.54
    spread: 0.000663
    instances: 10
    spreads: {world: 0.028501, start: 0.000663, cup: 0.07049, kettle: 0.05644, hand: 0.045609}
  aff70/m10:
    primitive: m10
    frame: start
    offset: [6.4e-05, 0.000102, -0.000535]
    orientation: [1.0, 0.000185, -0.000234, -6.7e-05]
    gripper_command: 0.0
    rest: [0.304406, 0.251827, 0.16818, -2.290102, -0.062602, 2.538138, 1.344825]
    duration: 0.52
    spread: 0.000453
    instances: 7
    spreads: {world: 0.041628, start: 0.000453, teabag: 0.075358, cup: 0.047932, hand: 0.080698}
  aff71/m02:
    primitive: m02
    frame: start
    offset: [8.5e-05, 0.000135, -0.00117]
    orientation: [1.0, -9.7e-05, -0.000317, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.521078, 0.570507, -0.039639, -2.169848, 0.051984, 2.738885, 0.183784]
    duration: 0.58
    spread: 0.000268
    instances: 6
    spreads: {world: 0.026903, start: 0.000268, cup: 0.028264, kettle: 0.052772, hand: 0.021205}
  aff75/m13:
    primitive: m13
    frame: start
    offset: [-1.0e-06, -0.123957, 0.072529]
    orientation: [-0.796274, 1.6e-05, 2.0e-06, 0.604937]
    gripper_command: 0.0
    rest: [-0.379513, 0.371348, -0.095709, -2.01407, 1.082913, 1.458884, -0.119638]
    duration: 2.2
    spread: 0.003076
    instances: 19
    spreads: {world: 0.02793, start: 0.003076, teabag: 0.010394, cup: 0.005663, hand: 0.050022}
  aff78/m27:
    primitive: m27
    frame: start
    offset: [-0.001557, -0.000243, -0.000173]
    orientation: [1.0, -2.0e-06, 0.00025, -3.3e-05]
    gripper_command: 0.08
    rest: [0.090771, 0.573061, 0.02101, -1.435726, -0.012361, 2.005073, 0.899566]
    duration: 0.44
    spread: 0.00027
    instances: 4
    spreads: {world: 0.016336, start: 0.00027, kettle: 0.049535, hand: 0.000703}
  aff79/m02:
    primitive: m02
    frame: start
    offset: [-6.3e-05, -0.00033, -0.002172]
    orientation: [1.0, -8.8e-05, -0.000331, 8.8e-05]
    gripper_command: 0.0
    rest: [-0.516604, 0.540916, -0.038923, -2.229807, 0.056027, 2.769755, 0.187235]
    duration: 0.6
    spread: 0.00056
    instances: 5
    spreads: {world: 0.047456, start: 0.00056, cup: 0.06019, kettle: 0.069126, hand: 0.044823}
  aff81/m10:
    primitive: m10
    frame: start
    offset: [-0.000245, 0.000397, -0.002261]
    orientation: [1.0, 0.000266, -0.00026, -6.7e-05]
    gripper_command: 0.0
    rest: [0.298269, 0.119596, 0.222123, -2.489111, -0.050645, 2.604789, 1.347348]
    duration: 0.6
    spread: 0.000198
    instances: 3
    spreads: {world: 0.00596, start: 0.000198, teabag: 0.004514, cup: 0.005962, kettle: 0.002721, hand: 0.00596}
  aff82/m18:
    primitive: m18
    frame: cup
    offset: [-0.00014, 0.219474, 0.08487]
    orientation: [1.0, 4.9e-05, -0.0001, -7.7e-05]
    gripper_command: 0.026667
    rest: [0.254512, 0.397245, 0.082788, -2.029907, -0.050969, 2.42572, 1.209407]
    duration: 0.28
    spread: 0.000362
    instances: 3
    spreads: {world: 0.045414, start: 0.000482, teabag: 0.001989, cup: 0.000362, hand: 0.054705}
  aff86/m24:
    primitive: m24
    frame: start
    offset: [-2.6e-05, 4.7e-05, -0.000105]
    orientation: [1.0, -0.0, -0.000151, 2.5e-05]
    gripper_command: 0.0
    rest: [-0.01147, 0.354427, -0.002899, -2.413616, 0.002776, 2.767665, 0.768896]
    duration: 0.48
    spread: 0.000166
    instances: 5
    spreads: {world: 0.030503, start: 0.000166, kettle: 0.002963, hand: 0.061447}
  aff88/m10:
    primitive: m10
    frame: start
    offset: [2.0e-05, 5.6e-05, -0.001275]
    orientation: [1.0, 3.3e-05, -0.00022, -7.4e-05]
    gripper_command: 0.0
    rest: [0.32316, 0.279931, 0.160307, -2.24789, -0.06345, 2.522765, 1.273298]
    duration: 0.6
    spread: 0.000141
    instances: 3
    spreads: {world: 0.040558, start: 0.000141, teabag: 0.082433, cup: 0.081278, hand: 0.069664}
  aff89/m10:
    primitive: m10
    frame: start
    offset: [-0.000185, 0.000369, -0.001589]
    orientation: [1.0, 0.000136, -0.000226, -7.3e-05]
    gripper_command: 0.0
    rest: [0.333873, 0.245897, 0.160118, -2.29862, -0.067397, 2.540679, 1.352213]
    duration: 0.6
    spread: 0.000451
    instances: 5
    spreads: {world: 0.020963, start: 0.000451, teabag: 0.067808, cup: 0.054262, kettle: 0.001816, hand: 0.057698}
  aff92/m24:
    primitive: m24
    frame: start
    offset: [-6.1e-05, 2.6e-05, -0.000101]
    orientation: [1.0, 2.0e-05, -0.000226, -1.7e-05]
    gripper_command: 0.0
    rest: [0.056012, 0.355476, 0.008767, -2.410683, -0.008131, 2.765683, 0.857823]
    duration: 0.48
    spread: 0.000372
    instances: 3
    spreads: {world: 0.000455, start: 0.000372, kettle: 0.001099, hand: 0.000469}
  aff103/m05:
    primitive: m05
    frame: start
    offset: [0.000737, 0.005292, -0.029821]
    orientation: [1.0, -0.000195, -0.000181, 2.2e-05]
    gripper_command: 0.0
    rest: [-0.001768, 0.137592, 0.046178, -2.434329, -0.01316, 2.568168, 0.833226]
    duration: 0.48
    spread: 0.001228
    instances: 4
    spreads: {world: 0.011885, start: 0.001228, cup: 0.003837, kettle: 0.050126, hand: 0.019007}
  aff104/m25:
    primitive: m25
    frame: hand
    offset: [-0.004534, -0.000734, 0.126344]
    orientation: [1.0, -4.0e-06, 0.000308, -1.6e-05]
    gripper_command: 0.0
    rest: [0.023816, 0.504699, 0.012116, -1.377406, -0.005743, 1.888753, 0.821272]
    duration: 1.28
    spread: 0.001263
    instances: 5
    spreads: {world: 0.039689, start: 0.052056, kettle: 0.051931, hand: 0.001263}
