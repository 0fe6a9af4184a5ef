format: skilligent.skills/1
skills:
  m00:
    primitive: m00
    frame: teabag
    offset: [0.000883, 0.000156, 0.027907]
    orientation: [1.0, -9.1e-05, -0.000327, 8.0e-05]
    gripper_command: 0.08
    rest: [-0.421044, 0.489026, -0.11589, -2.244384, 0.133099, 2.726669, 0.138426]
    duration: 1.6
    spread: 0.002769
    instances: 50
    spreads: {world: 0.02611, start: 0.025961, teabag: 0.002769, cup: 0.048411, kettle: 0.070662, hand: 0.056498}
  m01:
    primitive: m01
    frame: start
    offset: [-5.0e-06, 0.000156, -0.017964]
    orientation: [1.0, -9.4e-05, -0.000335, 9.4e-05]
    gripper_command: 0.08
    rest: [-0.468329, 0.527698, -0.069796, -2.235356, 0.094579, 2.75808, 0.166154]
    duration: 0.48
    spread: 0.000951
    instances: 50
    spreads: {world: 0.026431, start: 0.000951, teabag: 0.002789, cup: 0.049078, kettle: 0.070807, hand: 0.058345}
  m02:
    primitive: m02
    frame: start
    offset: [-6.2e-05, -0.000142, -0.002149]
    orientation: [1.0, -9.8e-05, -0.000319, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.497715, 0.540051, -0.041152, -2.231985, 0.056459, 2.770907, 0.191452]
    duration: 0.56
    spread: 0.00079
    instances: 50
    spreads: {world: 0.026158, start: 0.00079, cup: 0.048817, kettle: 0.070124, hand: 0.056958}
  m03:
    primitive: m03
    frame: start
    offset: [0.001136, 0.005946, 0.132188]
    orientation: [1.0, -0.000138, -0.000217, 0.000113]
    gripper_command: 0.0
    rest: [-0.451234, 0.229757, -0.087362, -2.274302, 0.033443, 2.496079, 0.219417]
    duration: 0.8
    spread: 0.008293
    instances: 50
    spreads: {world: 0.027029, start: 0.008293, cup: 0.050923, kettle: 0.072027, hand: 0.059883}
  m04:
    primitive: m04
    frame: cup
    offset: [0.000207, 1.8e-05, 0.09052]
    orientation: [1.0, -0.000131, -0.000161, 2.0e-05]
    gripper_command: 0.0
    rest: [-0.035727, 0.163654, 0.019012, -2.360375, -0.006977, 2.528712, 0.769558]
    duration: 1.0
    spread: 0.006293
    instances: 50
    spreads: {world: 0.042694, start: 0.050681, cup: 0.006293, kettle: 0.052962, hand: 0.061128}
  m05:
    primitive: m05
    frame: start
    offset: [-6.9e-05, -5.0e-06, -0.000754]
    orientation: [1.0, -9.1e-05, -0.000164, 1.7e-05]
    gripper_command: 0.010458
    rest: [-0.029251, 0.172888, 0.014931, -2.362755, -0.004483, 2.538654, 0.768031]
    duration: 0.24
    spread: 0.001218
    instances: 50
    spreads: {world: 0.042151, start: 0.001218, cup: 0.006085, kettle: 0.052867, hand: 0.060818}
  m06:
    primitive: m06
    frame: start
    offset: [-1.0e-06, 3.3e-05, 0.000498]
    orientation: [1.0, -3.0e-06, -0.000164, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.023124, 0.172252, 0.004915, -2.362174, -0.002064, 2.538443, 0.766569]
    duration: 0.34
    spread: 0.000385
    instances: 50
    spreads: {world: 0.042129, start: 0.000385, cup: 0.0058, kettle: 0.052859, hand: 0.061131}
  m07:
    primitive: m07
    frame: start
    offset: [-0.000396, 0.000301, 0.030498]
    orientation: [1.0, -1.2e-05, -0.000142, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.015278, 0.102114, 0.000424, -2.351215, -0.000106, 2.461988, 0.770052]
    duration: 0.6
    spread: 0.000992
    instances: 50
    spreads: {world: 0.040191, start: 0.000992, teabag: 0.009589, cup: 0.00663, kettle: 0.051415, hand: 0.059127}
  m08:
    primitive: m08
    frame: kettle
    offset: [-3.7e-05, -0.001996, 0.134581]
    orientation: [1.0, 0.00017, -0.000113, -4.5e-05]
    gripper_command: 0.08
    rest: [0.226114, -0.092432, 0.247091, -2.356577, 0.031679, 2.258527, 1.245844]
    duration: 1.0
    spread: 0.015895
    instances: 50
    spreads: {world: 0.034253, start: 0.048029, teabag: 0.073113, cup: 0.050876, kettle: 0.015895, hand: 0.050395}
  m09:
    primitive: m09
    frame: kettle
    offset: [0.000143, -0.000475, 0.014249]
    orientation: [1.0, 6.8e-05, -0.000247, -7.2e-05]
    gripper_command: 0.08
    rest: [0.282729, 0.144739, 0.205621, -2.443728, -0.059441, 2.583072, 1.297212]
    duration: 1.2
    spread: 0.003135
    instances: 50
    spreads: {world: 0.033051, start: 0.017568, teabag: 0.076461, cup: 0.052349, kettle: 0.003135, hand: 0.04266}
  m10:
    primitive: m10
    frame: start
    offset: [-5.6e-05, 5.6e-05, -0.001974]
    orientation: [1.0, 0.000161, -0.000246, -6.8e-05]
    gripper_command: 0.0
    rest: [0.299225, 0.149228, 0.189654, -2.443915, -0.058013, 2.589868, 1.293976]
    duration: 0.6
    spread: 0.000656
    instances: 50
    spreads: {world: 0.032575, start: 0.000656, teabag: 0.075858, cup: 0.052096, hand: 0.042338}
  m11:
    primitive: m11
    frame: start
    offset: [0.001069, -0.002153, 0.127785]
    orientation: [1.0, 0.000222, -0.000127, -3.6e-05]
    gripper_command: 0.0
    rest: [0.267701, -0.093433, 0.219612, -2.353181, 0.030276, 2.24933, 1.243705]
    duration: 1.0
    spread: 0.010413
    instances: 50
    spreads: {world: 0.036626, start: 0.010413, teabag: 0.072992, cup: 0.054281, hand: 0.047357}
  m12:
    primitive: m12
    frame: cup
    offset: [-1.5e-05, 0.109502, 0.126255]
    orientation: [1.0, 8.3e-05, -2.6e-05, -0.000783]
    gripper_command: 0.0
    rest: [0.108999, 0.113605, 0.085106, -2.325308, -0.014167, 2.438218, 0.985652]
    duration: 1.36
    spread: 0.003716
    instances: 50
    spreads: {world: 0.040853, start: 0.053025, teabag: 0.007547, cup: 0.003716, hand: 0.058518}
  m13:
    primitive: m13
    frame: start
    offset: [-4.2e-05, -0.123929, 0.072421]
    orientation: [-0.795971, 5.0e-06, 3.0e-06, 0.605335]
    gripper_command: 0.0
    rest: [-0.350025, 0.33383, -0.103164, -2.058882, 1.091409, 1.495693, -0.125266]
    duration: 2.32
    spread: 0.003465
    instances: 50
    spreads: {world: 0.039813, start: 0.003465, teabag: 0.007489, cup: 0.005565, hand: 0.059498}
  m14:
    primitive: m14
    frame: start
    offset: [-0.000698, 7.0e-06, 0.002228]
    orientation: [-0.795606, 9.8e-05, 0.000135, 0.605814]
    gripper_command: 0.0
    rest: [-0.398619, 0.31921, -0.033295, -2.062927, 1.076257, 1.49671, -0.116702]
    duration: 1.0
    spread: 0.001164
    instances: 50
    spreads: {world: 0.03939, start: 0.001164, teabag: 0.010003, cup: 0.006256, hand: 0.059447}
  m15:
    primitive: m15
    frame: start
    offset: [-7.3e-05, 0.001626, 0.097402]
    orientation: [0.876639, -0.000159, -0.000367, -0.481149]
    gripper_command: 0.0
    rest: [-0.306438, 0.059145, -0.062106, -2.039379, 0.907443, 1.605159, 0.15795]
    duration: 0.68
    spread: 0.001541
    instances: 50
    spreads: {world: 0.038825, start: 0.001541, teabag: 0.009136, cup: 0.005656, hand: 0.061565}
  m16:
    primitive: m16
    frame: cup
    offset: [0.000132, 0.159629, 0.226855]
    orientation: [0.970695, -0.00039, -0.001323, -0.24031]
    gripper_command: 0.0
    rest: [0.015828, -0.022305, 0.157955, -2.253321, 0.607716, 2.198175, 0.579581]
    duration: 0.48
    spread: 0.011173
    instances: 50
    spreads: {world: 0.031113, start: 0.012358, teabag: 0.0189, cup: 0.011173, hand: 0.059791}
  m17:
    primitive: m17
    frame: cup
    offset: [-0.000104, 0.219505, 0.088612]
    orientation: [0.999988, 0.00011, -0.000185, -0.004962]
    gripper_command: 0.0
    rest: [0.260207, 0.2656, 0.137124, -2.229727, -0.042453, 2.49566, 1.215796]
    duration: 0.8
    spread: 0.000883
    instances: 50
    spreads: {world: 0.041085, start: 0.011017, teabag: 0.004341, cup: 0.000883, hand: 0.060157}
  m18:
    primitive: m18
    frame: cup
    offset: [-0.00011, 0.219474, 0.084885]
    orientation: [1.0, 5.8e-05, -0.000169, -7.3e-05]
    gripper_command: 0.046784
    rest: [0.270627, 0.274736, 0.11997, -2.227329, -0.053794, 2.497858, 1.22086]
    duration: 0.36
    spread: 0.000523
    instances: 50
    spreads: {world: 0.041088, start: 0.00099, teabag: 0.003909, cup: 0.000523, hand: 0.059989}
  m19:
    primitive: m19
    frame: start
    offset: [3.9e-05, -4.5e-05, 0.003818]
    orientation: [1.0, 4.7e-05, -0.00016, -6.6e-05]
    gripper_command: 0.08
    rest: [0.272576, 0.263759, 0.116188, -2.224558, -0.050935, 2.461402, 1.216104]
    duration: 0.28
    spread: 0.003531
    instances: 50
    spreads: {world: 0.043438, start: 0.003531, teabag: 0.009165, cup: 0.00403, hand: 0.059254}
  m20:
    primitive: m20
    frame: cup
    offset: [-0.000167, 0.219429, 0.134358]
    orientation: [1.0, 5.5e-05, -0.000126, -6.9e-05]
    gripper_command: 0.08
    rest: [0.264495, 0.178862, 0.127013, -2.209557, -0.035579, 2.385297, 1.201113]
    duration: 0.32
    spread: 0.000989
    instances: 50
    spreads: {world: 0.039901, start: 0.005911, teabag: 0.004554, cup: 0.000989, kettle: 0.004731, hand: 0.059518}
  m21:
    primitive: m21
    frame: cup
    offset: [-7.6e-05, 0.002341, 0.127013]
    orientation: [1.0, -9.0e-05, -0.00013, 4.0e-06]
    gripper_command: 0.08
    rest: [0.005302, 0.108044, -0.017035, -2.344519, 0.001477, 2.433793, 0.770274]
    duration: 1.08
    spread: 0.012979
    instances: 50
    spreads: {world: 0.040187, start: 0.013079, teabag: 0.017435, cup: 0.012979, kettle: 0.016264, hand: 0.062149}
  m22:
    primitive: m22
    frame: cup
    offset: [0.000207, -1.3e-05, 0.00154]
    orientation: [1.0, -1.0e-06, -0.000198, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.010373, 0.385844, -0.007498, -2.35367, 0.007206, 2.739589, 0.761215]
    duration: 0.76
    spread: 0.000473
    instances: 50
    spreads: {world: 0.045895, start: 0.012452, teabag: 0.003628, cup: 0.000473, kettle: 0.00419, hand: 0.059258}
  m23:
    primitive: m23
    frame: cup
    offset: [0.000282, -1.7e-05, 0.001375]
    orientation: [1.0, -3.0e-06, -0.000229, 7.0e-06]
    gripper_command: 0.076522
    rest: [-0.013074, 0.386686, -0.004804, -2.351815, 0.004481, 2.740503, 0.761675]
    duration: 0.56
    spread: 0.000377
    instances: 50
    spreads: {world: 0.046065, start: 0.000414, teabag: 0.003561, cup: 0.000377, kettle: 0.004214, hand: 0.059268}
  m24:
    primitive: m24
    frame: start
    offset: [-3.2e-05, 7.0e-06, 0.000276]
    orientation: [1.0, 5.0e-06, -0.000202, 8.0e-06]
    gripper_command: 0.0
    rest: [-0.01396, 0.380951, -0.003766, -2.351661, 0.003458, 2.732606, 0.762747]
    duration: 0.6
    spread: 0.000821
    instances: 50
    spreads: {world: 0.046227, start: 0.000821, kettle: 0.004754, hand: 0.059405}
  m25:
    primitive: m25
    frame: hand
    offset: [-0.005068, -0.000331, 0.12596]
    orientation: [1.0, -9.0e-06, 0.000411, -1.3e-05]
    gripper_command: 0.0
    rest: [0.026342, 0.536163, 0.010308, -1.284882, -0.00526, 1.823326, 0.821429]
    duration: 1.52
    spread: 0.001232
    instances: 50
    spreads: {world: 0.048089, start: 0.057446, kettle: 0.061571, hand: 0.001232}
  m26:
    primitive: m26
    frame: start
    offset: [0.001058, 0.000137, -0.058142]
    orientation: [1.0, -1.6e-05, 0.000269, 0.0]
    gripper_command: 0.008081
    rest: [0.02808, 0.578998, 0.006749, -1.382012, -0.003835, 1.953606, 0.821092]
    duration: 0.78
    spread: 0.001109
    instances: 50
    spreads: {world: 0.048249, start: 0.001109, kettle: 0.062444, hand: 0.001185}
  m27:
    primitive: m27
    frame: start
    offset: [-0.001706, -8.3e-05, -6.6e-05]
    orientation: [1.0, -1.2e-05, 0.000296, -4.0e-06]
    gripper_command: 0.08
    rest: [0.028397, 0.573355, 0.006517, -1.393747, -0.003643, 1.956753, 0.820621]
    duration: 0.4
    spread: 0.000625
    instances: 50
    spreads: {world: 0.048199, start: 0.000625, kettle: 0.062139, hand: 0.001086}
  m28:
    primitive: m28
    frame: start
    offset: [-0.00035, 3.7e-05, 0.039525]
    orientation: [1.0, -1.8e-05, 0.000352, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028762, 0.5443, 0.006317, -1.325112, -0.00334, 1.870021, 0.820228]
    duration: 0.68
    spread: 0.000497
    instances: 50
    spreads: {world: 0.048045, start: 0.000497, teabag: 0.00415, cup: 0.001113, kettle: 0.062158, hand: 0.001372}
  aff00/m00:
    primitive: m00
    frame: teabag
    offset: [0.00091, -2.6e-05, 0.028141]
    orientation: [1.0, -8.9e-05, -0.000326, 8.1e-05]
    gripper_command: 0.08
    rest: [-0.416624, 0.492705, -0.113029, -2.230278, 0.132131, 2.72064, 0.146069]
    duration: 1.6
    spread: 0.002662
    instances: 45
    spreads: {world: 0.025443, start: 0.025435, teabag: 0.002662, cup: 0.03264, kettle: 0.072401, hand: 0.059428}
  aff00/m21:
    primitive: m21
    frame: kettle
    offset: [0.004161, -0.217023, 0.051501]
    orientation: [1.0, -8.6e-05, -0.000136, 1.1e-05]
    gripper_command: 0.08
    rest: [-0.021736, 0.132263, -0.028213, -2.333764, 0.006206, 2.461781, 0.731024]
    duration: 1.2
    spread: 0.009084
    instances: 3
    spreads: {world: 0.010561, start: 0.01035, teabag: 0.013093, cup: 0.010466, kettle: 0.009084, hand: 0.010561}
  aff00/m22:
    primitive: m22
    frame: cup
    offset: [0.000182, 4.9e-05, 0.001536]
    orientation: [1.0, 0.0, -0.000198, 8.0e-06]
    gripper_command: 0.08
    rest: [-0.023952, 0.384019, -0.011206, -2.356955, 0.010509, 2.739128, 0.73612]
    duration: 0.8
    spread: 0.000495
    instances: 27
    spreads: {world: 0.044474, start: 0.009076, teabag: 0.004113, cup: 0.000495, kettle: 0.003331, hand: 0.063521}
  aff01/m01:
    primitive: m01
    frame: start
    offset: [-4.7e-05, 0.000189, -0.019064]
    orientation: [1.0, -7.1e-05, -0.000302, 8.5e-05]
    gripper_command: 0.08
    rest: [-0.359474, 0.540477, -0.050074, -2.224025, 0.069409, 2.762452, 0.319572]
    duration: 0.58
    spread: 0.00115
    instances: 14
    spreads: {world: 0.019376, start: 0.00115, teabag: 0.002141, cup: 0.016018, kettle: 0.029836, hand: 0.045629}
  aff02/m02:
    primitive: m02
    frame: start
    offset: [-5.9e-05, -0.000107, -0.002075]
    orientation: [1.0, -9.9e-05, -0.000328, 9.9e-05]
    gripper_command: 0.0
    rest: [-0.493867, 0.53691, -0.04404, -2.239012, 0.0601, 2.773924, 0.198023]
    duration: 0.52
    spread: 0.00061
    instances: 29
    spreads: {world: 0.02793, start: 0.00061, cup: 0.065264, kettle: 0.062126, hand: 0.049881}
  aff03/m03:
    primitive: m03
    frame: start
    offset: [0.000931, 0.005571, 0.136962]
    orientation: [1.0, -0.000139, -0.000188, 0.00011]
    gripper_command: 0.0
    rest: [-0.446436, 0.226456, -0.086725, -2.258999, 0.032533, 2.483429, 0.22814]
    duration: 0.88
    spread: 0.005047
    instances: 23
    spreads: {world: 0.044076, start: 0.005047, cup: 0.063091, kettle: 0.083189, hand: 0.06726}
  aff04/m04:
    primitive: m04
    frame: cup
    offset: [0.000207, 1.8e-05, 0.09052]
    orientation: [1.0, -0.000131, -0.000161, 2.0e-05]
    gripper_command: 0.0
    rest: [-0.035727, 0.163654, 0.019012, -2.360375, -0.006977, 2.528712, 0.769558]
    duration: 1.0
    spread: 0.006293
    instances: 50
    spreads: {world: 0.042694, start: 0.050681, cup: 0.006293, kettle: 0.052962, hand: 0.061128}
  aff04/m26:
    primitive: m26
    frame: start
    offset: [0.000264, 0.000444, -0.05861]
    orientation: [1.0, -4.0e-06, 0.000208, -3.2e-05]
    gripper_command: 0.006584
    rest: [0.094942, 0.567299, 0.024121, -1.474602, -0.01444, 2.042064, 0.907414]
    duration: 0.88
    spread: 0.000647
    instances: 5
    spreads: {world: 0.001247, start: 0.000647, kettle: 0.002797, hand: 0.001}
  aff05/m01:
    primitive: m01
    frame: start
    offset: [-0.000246, 0.000817, -0.004403]
    orientation: [1.0, -9.8e-05, -0.000335, 9.4e-05]
    gripper_command: 0.08
    rest: [-0.466331, 0.506336, -0.081974, -2.227982, 0.097923, 2.72972, 0.159378]
    duration: 0.48
    spread: 0.000754
    instances: 5
    spreads: {world: 0.007669, start: 0.000754, teabag: 0.002529, cup: 0.032503, kettle: 0.069096, hand: 0.029103}
  aff05/m05:
    primitive: m05
    frame: start
    offset: [5.0e-06, -5.0e-06, -0.000754]
    orientation: [1.0, -0.000108, -0.000175, 1.9e-05]
    gripper_command: 0.008889
    rest: [-0.028613, 0.148419, 0.016627, -2.422689, -0.004483, 2.548809, 0.770381]
    duration: 0.24
    spread: 0.00102
    instances: 34
    spreads: {world: 0.026874, start: 0.00102, cup: 0.005629, kettle: 0.045191, hand: 0.060125}
  aff05/m18:
    primitive: m18
    frame: cup
    offset: [-0.00028, 0.219788, 0.084968]
    orientation: [1.0, 6.1e-05, -0.000145, -7.5e-05]
    gripper_command: 0.046784
    rest: [0.268551, 0.334695, 0.110349, -2.131045, -0.051852, 2.462508, 1.187506]
    duration: 0.38
    spread: 0.000403
    instances: 8
    spreads: {world: 0.034352, start: 0.001068, teabag: 0.002755, cup: 0.000403, hand: 0.073143}
  aff05/m19:
    primitive: m19
    frame: start
    offset: [3.4e-05, -2.3e-05, 0.000347]
    orientation: [1.0, 5.0e-05, -0.000168, -6.6e-05]
    gripper_command: 0.08
    rest: [0.253124, 0.263917, 0.117745, -2.2402, -0.05109, 2.503075, 1.193992]
    duration: 0.2
    spread: 0.00031
    instances: 11
    spreads: {world: 0.017516, start: 0.00031, teabag: 0.006514, cup: 0.000633, hand: 0.068932}
  aff05/m23:
    primitive: m23
    frame: cup
    offset: [0.000264, -5.0e-06, 0.001353]
    orientation: [1.0, -5.0e-06, -0.000229, 6.0e-06]
    gripper_command: 0.076522
    rest: [-0.014655, 0.383979, -0.004691, -2.358031, 0.004358, 2.741413, 0.761799]
    duration: 0.56
    spread: 0.000364
    instances: 47
    spreads: {world: 0.036302, start: 0.000392, teabag: 0.003528, cup: 0.000364, kettle: 0.003536, hand: 0.0538}
  aff06/m05:
    primitive: m05
    frame: start
    offset: [-0.000246, 2.6e-05, 0.000828]
    orientation: [1.0, -1.2e-05, -0.000112, 1.0e-05]
    gripper_command: 0.039526
    rest: [-0.03992, 0.322891, 0.006564, -2.158742, -0.003066, 2.479341, 0.754187]
    duration: 0.24
    spread: 0.000165
    instances: 6
    spreads: {world: 0.016327, start: 0.000165, cup: 0.004875, kettle: 0.033846, hand: 0.030564}
  aff06/m06:
    primitive: m06
    frame: start
    offset: [3.3e-05, 3.3e-05, 0.000513]
    orientation: [1.0, -1.0e-06, -0.000172, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.020302, 0.160861, 0.009419, -2.378777, -0.002246, 2.545505, 0.773727]
    duration: 0.36
    spread: 0.000373
    instances: 42
    spreads: {world: 0.030865, start: 0.000373, cup: 0.00576, kettle: 0.044549, hand: 0.061727}
  aff07/m07:
    primitive: m07
    frame: start
    offset: [-0.000266, 0.000218, 0.030417]
    orientation: [1.0, -2.0e-06, -0.000148, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.027087, 0.078991, -0.006598, -2.390873, 0.000811, 2.463913, 0.752275]
    duration: 0.56
    spread: 0.000832
    instances: 10
    spreads: {world: 0.013442, start: 0.000832, teabag: 0.00634, cup: 0.005002, kettle: 0.013014, hand: 0.028525}
  aff07/m11:
    primitive: m11
    frame: start
    offset: [0.000682, -0.002202, 0.114274]
    orientation: [1.0, 0.000239, -0.000135, -5.5e-05]
    gripper_command: 0.0
    rest: [0.266817, 0.020978, 0.181186, -2.229202, -0.004598, 2.265126, 1.235872]
    duration: 0.96
    spread: 0.007683
    instances: 4
    spreads: {world: 0.014901, start: 0.007683, teabag: 0.029135, cup: 0.014891, hand: 0.01333}
  aff07/m20:
    primitive: m20
    frame: cup
    offset: [3.1e-05, 0.219775, 0.134625]
    orientation: [1.0, 5.1e-05, -0.000126, -6.2e-05]
    gripper_command: 0.08
    rest: [0.244734, 0.168563, 0.129008, -2.222945, -0.030919, 2.390046, 1.18037]
    duration: 0.36
    spread: 0.0006
    instances: 10
    spreads: {world: 0.010312, start: 0.000915, teabag: 0.003742, cup: 0.0006, kettle: 0.001706, hand: 0.036993}
  aff08/m08:
    primitive: m08
    frame: kettle
    offset: [-3.7e-05, -0.001996, 0.134581]
    orientation: [1.0, 0.00017, -0.000113, -4.5e-05]
    gripper_command: 0.08
    rest: [0.226114, -0.092432, 0.247091, -2.356577, 0.031679, 2.258527, 1.245844]
    duration: 1.0
    spread: 0.015895
    instances: 50
    spreads: {world: 0.034253, start: 0.048029, teabag: 0.073113, cup: 0.050876, kettle: 0.015895, hand: 0.050395}
  aff09/m09:
    primitive: m09
    frame: kettle
    offset: [-0.000223, -0.000143, 0.014309]
    orientation: [1.0, 6.6e-05, -0.000248, -7.0e-05]
    gripper_command: 0.08
    rest: [0.27396, 0.142782, 0.203144, -2.446704, -0.058118, 2.584549, 1.283701]
    duration: 1.2
    spread: 0.003421
    instances: 18
    spreads: {world: 0.030359, start: 0.017877, teabag: 0.05005, cup: 0.047589, kettle: 0.003421, hand: 0.040641}
  aff09/m22:
    primitive: m22
    frame: cup
    offset: [0.000134, -8.5e-05, 0.001456]
    orientation: [1.0, 6.0e-06, -0.000233, -1.0e-05]
    gripper_command: 0.08
    rest: [0.032179, 0.383081, 0.00429, -2.359615, -0.003971, 2.74216, 0.826861]
    duration: 0.8
    spread: 0.000422
    instances: 13
    spreads: {world: 0.039287, start: 0.008573, teabag: 0.002885, cup: 0.000422, kettle: 0.003594, hand: 0.055297}
  aff10/m10:
    primitive: m10
    frame: start
    offset: [-6.8e-05, 0.000119, -0.001974]
    orientation: [1.0, 0.000133, -0.000241, -7.0e-05]
    gripper_command: 0.0
    rest: [0.299115, 0.149228, 0.187652, -2.443915, -0.058884, 2.588836, 1.293976]
    duration: 0.6
    spread: 0.000665
    instances: 32
    spreads: {world: 0.032619, start: 0.000665, teabag: 0.075964, cup: 0.050667, hand: 0.042083}
  aff11/m07:
    primitive: m07
    frame: start
    offset: [-0.00141, 0.004941, 0.033589]
    orientation: [1.0, -5.7e-05, -0.000141, 6.0e-06]
    gripper_command: 0.08
    rest: [-0.026922, 0.103221, -0.006826, -2.355348, 0.001095, 2.465382, 0.75159]
    duration: 0.64
    spread: 0.000967
    instances: 4
    spreads: {world: 0.006458, start: 0.000967, teabag: 0.009194, cup: 0.002825, kettle: 0.005463, hand: 0.005687}
  aff11/m11:
    primitive: m11
    frame: start
    offset: [0.001274, -0.002081, 0.127672]
    orientation: [1.0, 0.000193, -0.000127, -2.9e-05]
    gripper_command: 0.0
    rest: [0.226248, -0.14613, 0.217521, -2.393534, 0.039982, 2.25227, 1.200815]
    duration: 1.08
    spread: 0.009781
    instances: 8
    spreads: {world: 0.016908, start: 0.009781, teabag: 0.018418, cup: 0.017274, hand: 0.025648}
  aff11/m20:
    primitive: m20
    frame: cup
    offset: [-0.000178, 0.219574, 0.133731]
    orientation: [1.0, 4.2e-05, -0.000126, -5.6e-05]
    gripper_command: 0.08
    rest: [0.232954, 0.169461, 0.12425, -2.224175, -0.030403, 2.396499, 1.160435]
    duration: 0.28
    spread: 0.000558
    instances: 3
    spreads: {world: 0.002277, start: 0.002746, teabag: 0.003435, cup: 0.000558, hand: 0.002277}
  aff12/m12:
    primitive: m12
    frame: cup
    offset: [0.000139, 0.107773, 0.126287]
    orientation: [1.0, 0.000105, -2.1e-05, -0.000659]
    gripper_command: 0.0
    rest: [0.107875, 0.090314, 0.080753, -2.356879, -0.012261, 2.447089, 0.977002]
    duration: 1.36
    spread: 0.003533
    instances: 15
    spreads: {world: 0.028625, start: 0.049717, teabag: 0.005831, cup: 0.003533, hand: 0.062073}
  aff12/m21:
    primitive: m21
    frame: start
    offset: [0.000207, -0.217417, -0.006819]
    orientation: [1.0, -9.0e-05, -0.000127, 3.0e-06]
    gripper_command: 0.08
    rest: [0.018813, 0.108946, -0.007913, -2.349744, 0.000369, 2.418617, 0.795902]
    duration: 1.08
    spread: 0.012909
    instances: 38
    spreads: {world: 0.039018, start: 0.012909, teabag: 0.016753, cup: 0.012917, kettle: 0.016785, hand: 0.060253}
  aff13/m13:
    primitive: m13
    frame: start
    offset: [-8.2e-05, -0.122947, 0.072762]
    orientation: [-0.798267, 2.0e-06, 1.4e-05, 0.602304]
    gripper_command: 0.0
    rest: [-0.265235, 0.260847, -0.13591, -2.174485, 1.115419, 1.499041, -0.133538]
    duration: 2.28
    spread: 0.003348
    instances: 9
    spreads: {world: 0.017501, start: 0.003348, teabag: 0.007065, cup: 0.005226, hand: 0.020965}
  aff14/m14:
    primitive: m14
    frame: start
    offset: [-0.000671, -6.8e-05, 0.001922]
    orientation: [-0.794752, 9.8e-05, 0.000134, 0.606934]
    gripper_command: 0.0
    rest: [-0.392669, 0.31354, -0.042308, -2.06655, 1.076257, 1.484128, -0.120765]
    duration: 0.96
    spread: 0.000886
    instances: 42
    spreads: {world: 0.033239, start: 0.000886, teabag: 0.008807, cup: 0.005727, hand: 0.058709}
  aff15/m15:
    primitive: m15
    frame: start
    offset: [-7.3e-05, 0.001626, 0.097402]
    orientation: [0.876639, -0.000159, -0.000367, -0.481149]
    gripper_command: 0.0
    rest: [-0.306438, 0.059145, -0.062106, -2.039379, 0.907443, 1.605159, 0.15795]
    duration: 0.68
    spread: 0.001541
    instances: 50
    spreads: {world: 0.038825, start: 0.001541, teabag: 0.009136, cup: 0.005656, hand: 0.061565}
  aff16/m16:
    primitive: m16
    frame: cup
    offset: [2.0e-05, 0.156604, 0.227695]
    orientation: [0.968599, -0.000449, -0.001375, -0.248625]
    gripper_command: 0.0
    rest: [0.022331, -0.067566, 0.160112, -2.291617, 0.656397, 2.208781, 0.586223]
    duration: 0.44
    spread: 0.010236
    instances: 24
    spreads: {world: 0.01658, start: 0.011557, teabag: 0.013619, cup: 0.010236, hand: 0.038354}
  aff16/m17:
    primitive: m17
    frame: cup
    offset: [-0.000115, 0.219464, 0.088713]
    orientation: [0.999987, 0.00011, -0.000185, -0.005091]
    gripper_command: 0.0
    rest: [0.271917, 0.272893, 0.134579, -2.217408, -0.042072, 2.49253, 1.218764]
    duration: 0.8
    spread: 0.000763
    instances: 42
    spreads: {world: 0.045556, start: 0.009907, teabag: 0.004258, cup: 0.000763, hand: 0.051154}
  aff16/m22:
    primitive: m22
    frame: cup
    offset: [7.8e-05, 7.1e-05, 0.001773]
    orientation: [1.0, -4.0e-06, -0.00017, 8.0e-06]
    gripper_command: 0.08
    rest: [-0.016444, 0.477169, -0.009745, -2.180784, 0.009655, 2.65768, 0.749808]
    duration: 0.7
    spread: 0.00053
    instances: 4
    spreads: {world: 0.012511, start: 0.004452, teabag: 0.004082, cup: 0.00053, kettle: 0.006199, hand: 0.029125}
  aff17/m18:
    primitive: m18
    frame: cup
    offset: [2.1e-05, 0.219391, 0.084846]
    orientation: [1.0, 6.7e-05, -0.000187, -7.8e-05]
    gripper_command: 0.032323
    rest: [0.282606, 0.266366, 0.135374, -2.240431, -0.058449, 2.503729, 1.230486]
    duration: 0.36
    spread: 0.000411
    instances: 9
    spreads: {world: 0.02709, start: 0.00096, teabag: 0.003298, cup: 0.000411, hand: 0.048306}
  aff18/m18:
    primitive: m18
    frame: cup
    offset: [-7.6e-05, 0.219528, 0.084899]
    orientation: [1.0, 5.6e-05, -0.000169, -7.0e-05]
    gripper_command: 0.050794
    rest: [0.25399, 0.266576, 0.122047, -2.239987, -0.053182, 2.503569, 1.213062]
    duration: 0.4
    spread: 0.000528
    instances: 27
    spreads: {world: 0.035905, start: 0.001138, teabag: 0.004334, cup: 0.000528, hand: 0.063409}
  aff18/m19:
    primitive: m19
    frame: start
    offset: [2.4e-05, -0.000101, 0.004339]
    orientation: [1.0, 4.6e-05, -0.00017, -6.3e-05]
    gripper_command: 0.08
    rest: [0.291819, 0.256866, 0.123639, -2.246035, -0.052523, 2.477732, 1.251871]
    duration: 0.3
    spread: 0.004195
    instances: 10
    spreads: {world: 0.027222, start: 0.004195, teabag: 0.005426, cup: 0.004736, hand: 0.051621}
  aff19/m07:
    primitive: m07
    frame: start
    offset: [-0.000219, 0.000138, 0.030307]
    orientation: [1.0, 0.0, -0.000152, -5.0e-06]
    gripper_command: 0.08
    rest: [0.014155, 0.079952, 0.02342, -2.402779, -0.002618, 2.469432, 0.827737]
    duration: 0.54
    spread: 0.000595
    instances: 26
    spreads: {world: 0.040196, start: 0.000595, teabag: 0.008908, cup: 0.006235, kettle: 0.072292, hand: 0.066697}
  aff19/m11:
    primitive: m11
    frame: start
    offset: [0.001132, -0.000991, 0.117599]
    orientation: [1.0, 0.000171, -0.000137, -3.1e-05]
    gripper_command: 0.0
    rest: [0.246401, -0.103259, 0.22532, -2.380129, 0.030547, 2.284757, 1.236506]
    duration: 1.12
    spread: 0.008742
    instances: 7
    spreads: {world: 0.014109, start: 0.008742, teabag: 0.049084, cup: 0.039814, hand: 0.039687}
  aff19/m19:
    primitive: m19
    frame: cup
    offset: [8.0e-06, 0.219378, 0.110783]
    orientation: [1.0, 5.0e-05, -0.000125, -7.7e-05]
    gripper_command: 0.08
    rest: [0.326035, 0.302156, 0.127823, -2.102694, -0.053531, 2.399809, 1.293268]
    duration: 0.46
    spread: 0.002828
    instances: 4
    spreads: {world: 0.028791, start: 0.003053, teabag: 0.006276, cup: 0.002828, kettle: 0.004958, hand: 0.05434}
  aff19/m20:
    primitive: m20
    frame: cup
    offset: [-0.000118, 0.219368, 0.134261]
    orientation: [1.0, 5.8e-05, -0.000138, -7.3e-05]
    gripper_command: 0.08
    rest: [0.29218, 0.189675, 0.141674, -2.194284, -0.037438, 2.380042, 1.224976]
    duration: 0.32
    spread: 0.001135
    instances: 28
    spreads: {world: 0.038365, start: 0.006991, teabag: 0.004417, cup: 0.001135, kettle: 0.004457, hand: 0.065387}
  aff20/m24:
    primitive: m24
    frame: start
    offset: [-3.1e-05, -9.0e-06, -0.000168]
    orientation: [1.0, 2.6e-05, -0.000176, 1.1e-05]
    gripper_command: 0.0
    rest: [-0.011597, 0.35289, -0.002899, -2.416376, 0.002776, 2.769019, 0.768857]
    duration: 0.44
    spread: 0.000273
    instances: 17
    spreads: {world: 0.027137, start: 0.000273, kettle: 0.002934, hand: 0.050925}
  aff21/m25:
    primitive: m25
    frame: hand
    offset: [-0.004664, -0.000884, 0.126394]
    orientation: [1.0, 5.0e-06, 0.000381, -5.7e-05]
    gripper_command: 0.0
    rest: [0.086952, 0.521658, 0.035366, -1.299262, -0.019371, 1.858798, 0.909855]
    duration: 1.52
    spread: 0.000872
    instances: 7
    spreads: {world: 0.014707, start: 0.056256, kettle: 0.050194, hand: 0.000872}
  aff22/m03:
    primitive: m03
    frame: start
    offset: [0.001442, 0.005922, 0.12332]
    orientation: [1.0, -0.000119, -0.000232, 0.000119]
    gripper_command: 0.0
    rest: [-0.456934, 0.239546, -0.085601, -2.291431, 0.033488, 2.507759, 0.217613]
    duration: 0.76
    spread: 0.009109
    instances: 9
    spreads: {world: 0.016947, start: 0.009109, cup: 0.044971, kettle: 0.028521, hand: 0.049508}
  aff22/m26:
    primitive: m26
    frame: start
    offset: [0.000999, 6.5e-05, -0.058084]
    orientation: [1.0, -1.6e-05, 0.00027, 2.0e-06]
    gripper_command: 0.008081
    rest: [0.023294, 0.592293, 0.005146, -1.37414, -0.003087, 1.943697, 0.81528]
    duration: 0.76
    spread: 0.00116
    instances: 38
    spreads: {world: 0.0444, start: 0.00116, kettle: 0.051037, hand: 0.001254}
  aff23/m27:
    primitive: m27
    frame: start
    offset: [-0.00157, -7.6e-05, -3.3e-05]
    orientation: [1.0, -1.2e-05, 0.000272, -4.0e-06]
    gripper_command: 0.08
    rest: [0.028889, 0.587524, 0.005623, -1.401452, -0.003471, 1.969308, 0.82039]
    duration: 0.36
    spread: 0.000357
    instances: 37
    spreads: {world: 0.047832, start: 0.000357, kettle: 0.062058, hand: 0.001162}
  aff24/m28:
    primitive: m28
    frame: start
    offset: [-0.000356, 3.5e-05, 0.039535]
    orientation: [1.0, -1.8e-05, 0.000362, -5.0e-06]
    gripper_command: 0.08
    rest: [0.028728, 0.527731, 0.005513, -1.318765, -0.003252, 1.858943, 0.820153]
    duration: 0.68
    spread: 0.000501
    instances: 49
    spreads: {world: 0.048148, start: 0.000501, teabag: 0.004064, cup: 0.00109, kettle: 0.063551, hand: 0.001395}
  aff25/m10:
    primitive: m10
    frame: start
    offset: [-2.7e-05, 3.5e-05, -0.002265]
    orientation: [1.0, 0.00024, -0.00026, -6.7e-05]
    gripper_command: 0.0
    rest: [0.322971, 0.153602, 0.205078, -2.441208, -0.063482, 2.589397, 1.347348]
    duration: 0.56
    spread: 0.00041
    instances: 9
    spreads: {world: 0.034161, start: 0.00041, teabag: 0.082004, cup: 0.03973, kettle: 0.002187, hand: 0.031938}
  aff27/m12:
    primitive: m12
    frame: cup
    offset: [0.000661, 0.110242, 0.126255]
    orientation: [1.0, 8.5e-05, -2.7e-05, -0.000855]
    gripper_command: 0.0
    rest: [0.113674, 0.11606, 0.085989, -2.320901, -0.014594, 2.437369, 0.99102]
    duration: 1.36
    spread: 0.003572
    instances: 30
    spreads: {world: 0.043484, start: 0.05087, teabag: 0.00707, cup: 0.003572, hand: 0.052949}
  aff27/m16:
    primitive: m16
    frame: cup
    offset: [4.2e-05, 0.158143, 0.227671]
    orientation: [0.970537, -0.000344, -0.001196, -0.240951]
    gripper_command: 0.0
    rest: [-0.016428, 0.043644, 0.157293, -2.166358, 0.60113, 2.189601, 0.572479]
    duration: 0.52
    spread: 0.012507
    instances: 20
    spreads: {world: 0.032346, start: 0.014493, teabag: 0.026374, cup: 0.012507, hand: 0.041213}
  aff28/m13:
    primitive: m13
    frame: start
    offset: [-3.9e-05, -0.124169, 0.072349]
    orientation: [-0.795442, 5.0e-06, 4.0e-06, 0.60603]
    gripper_command: 0.0
    rest: [-0.34315, 0.309731, -0.014731, -2.067335, 1.116705, 1.501173, -0.097885]
    duration: 2.28
    spread: 0.003334
    instances: 18
    spreads: {world: 0.043767, start: 0.003334, teabag: 0.006397, cup: 0.004402, hand: 0.05364}
  aff29/m18:
    primitive: m18
    frame: cup
    offset: [-0.000213, 0.219369, 0.0848]
    orientation: [1.0, 6.5e-05, -0.00015, -8.0e-05]
    gripper_command: 0.052593
    rest: [0.314438, 0.338951, 0.108359, -2.124676, -0.055961, 2.460863, 1.257552]
    duration: 0.42
    spread: 0.000523
    instances: 4
    spreads: {world: 0.038999, start: 0.000554, teabag: 0.036742, cup: 0.000523, hand: 0.083084}
  aff29/m19:
    primitive: m19
    frame: start
    offset: [4.4e-05, -3.9e-05, 0.004307]
    orientation: [1.0, 4.4e-05, -0.000162, -6.2e-05]
    gripper_command: 0.08
    rest: [0.253334, 0.257495, 0.115794, -2.240239, -0.048888, 2.496073, 1.199571]
    duration: 0.28
    spread: 0.001628
    instances: 16
    spreads: {world: 0.023689, start: 0.001628, teabag: 0.004916, cup: 0.001701, hand: 0.065786}
  aff30/m21:
    primitive: m21
    frame: cup
    offset: [0.002608, 0.002573, 0.130165]
    orientation: [1.0, -8.4e-05, -0.000114, 1.1e-05]
    gripper_command: 0.08
    rest: [-0.003885, 0.128401, -0.020393, -2.283201, 0.003504, 2.425011, 0.757689]
    duration: 1.14
    spread: 0.009127
    instances: 4
    spreads: {world: 0.041975, start: 0.014149, teabag: 0.010937, cup: 0.009127, kettle: 0.017486, hand: 0.04825}
  aff31/m24:
    primitive: m24
    frame: start
    offset: [6.3e-05, -7.0e-06, 0.001881]
    orientation: [1.0, -3.0e-06, -0.000225, 7.0e-06]
    gripper_command: 0.0
    rest: [-0.033414, 0.383938, -0.005996, -2.34547, 0.005735, 2.727928, 0.740329]
    duration: 0.68
    spread: 0.000793
    instances: 27
    spreads: {world: 0.056484, start: 0.000793, kettle: 0.003935, hand: 0.063839}
  aff32/m25:
    primitive: m25
    frame: hand
    offset: [-0.005541, -0.000526, 0.126035]
    orientation: [1.0, -5.0e-06, 0.000452, -1.5e-05]
    gripper_command: 0.0
    rest: [0.02427, 0.516854, 0.012247, -1.264785, -0.005769, 1.80039, 0.821771]
    duration: 1.48
    spread: 0.001113
    instances: 17
    spreads: {world: 0.056303, start: 0.059468, kettle: 0.068328, hand: 0.001113}
  aff33/m27:
    primitive: m27
    frame: start
    offset: [-0.002572, -0.000139, -0.000374]
    orientation: [1.0, -1.7e-05, 0.000302, -3.0e-06]
    gripper_command: 0.08
    rest: [0.027614, 0.52462, 0.007831, -1.391515, -0.004041, 1.916599, 0.82136]
    duration: 0.54
    spread: 0.00041
    instances: 8
    spreads: {world: 0.026238, start: 0.00041, kettle: 0.057479, hand: 0.000903}
  aff35/m25:
    primitive: m25
    frame: hand
    offset: [-0.004748, -6.4e-05, 0.125553]
    orientation: [1.0, -2.1e-05, 0.000333, 0.0]
    gripper_command: 0.0
    rest: [0.019185, 0.508789, 0.006045, -1.376014, -0.003072, 1.883567, 0.81077]
    duration: 1.56
    spread: 0.001374
    instances: 12
    spreads: {world: 0.028695, start: 0.024889, kettle: 0.038566, hand: 0.001374}
  aff36/m02:
    primitive: m02
    frame: start
    offset: [-2.3e-05, -4.7e-05, -0.001706]
    orientation: [1.0, -0.000102, -0.00033, 9.3e-05]
    gripper_command: 0.0
    rest: [-0.495861, 0.531065, -0.042524, -2.250561, 0.057373, 2.779847, 0.191643]
    duration: 0.52
    spread: 0.000637
    instances: 12
    spreads: {world: 0.026899, start: 0.000637, cup: 0.056822, kettle: 0.068901, hand: 0.066479}
  aff37/m03:
    primitive: m03
    frame: start
    offset: [0.000757, 0.005651, 0.140341]
    orientation: [1.0, -8.5e-05, -0.000184, 8.2e-05]
    gripper_command: 0.0
    rest: [-0.391937, 0.223352, -0.07852, -2.280099, 0.028257, 2.480913, 0.293622]
    duration: 0.8
    spread: 0.006087
    instances: 6
    spreads: {world: 0.052176, start: 0.006087, cup: 0.051333, kettle: 0.074476, hand: 0.068793}
  aff37/m26:
    primitive: m26
    frame: start
    offset: [0.001267, 0.000351, -0.058132]
    orientation: [1.0, -3.2e-05, 0.000255, -6.0e-06]
    gripper_command: 0.009877
    rest: [0.027341, 0.510171, 0.009441, -1.4249, -0.004928, 1.932528, 0.821657]
    duration: 0.92
    spread: 0.000621
    instances: 5
    spreads: {world: 0.001715, start: 0.000621, kettle: 0.004438, hand: 0.000847}
  aff38/m09:
    primitive: m09
    frame: kettle
    offset: [0.000196, -0.000522, 0.014218]
    orientation: [1.0, 7.3e-05, -0.000247, -7.2e-05]
    gripper_command: 0.08
    rest: [0.279156, 0.144007, 0.207572, -2.44379, -0.055955, 2.583454, 1.304567]
    duration: 1.2
    spread: 0.003277
    instances: 23
    spreads: {world: 0.025412, start: 0.014132, teabag: 0.07854, cup: 0.046726, kettle: 0.003277, hand: 0.041269}
  aff39/m25:
    primitive: m25
    frame: hand
    offset: [-0.005114, 0.000165, 0.125915]
    orientation: [1.0, -4.2e-05, 0.000419, 4.2e-05]
    gripper_command: 0.0
    rest: [-0.022285, 0.572593, -0.010736, -1.260135, 0.006359, 1.833249, 0.75032]
    duration: 1.48
    spread: 0.000896
    instances: 11
    spreads: {world: 0.017329, start: 0.070758, kettle: 0.072853, hand: 0.000896}
  aff40/m10:
    primitive: m10
    frame: start
    offset: [-3.4e-05, -0.000128, -0.000244]
    orientation: [1.0, 0.000181, -0.000254, -6.5e-05]
    gripper_command: 0.0
    rest: [0.300129, 0.183519, 0.184375, -2.391955, -0.05583, 2.571681, 1.312835]
    duration: 0.56
    spread: 0.000588
    instances: 4
    spreads: {world: 0.040705, start: 0.000588, teabag: 0.059562, cup: 0.04779, hand: 0.052389}
  aff41/m00:
    primitive: m00
    frame: world
    offset: [0.439112, -0.295361, 0.041603]
    orientation: [1.0, -0.0001, -0.000363, 7.6e-05]
    gripper_command: 0.08
    rest: [-0.45315, 0.476677, -0.123278, -2.275154, 0.144349, 2.743373, 0.090604]
    duration: 1.6
    spread: 0.002176
    instances: 5
    spreads: {world: 0.002176, start: 0.002346, teabag: 0.00218, cup: 0.002176, kettle: 0.002176, hand: 0.002176}
  aff42/m01:
    primitive: m01
    frame: start
    offset: [1.1e-05, 7.8e-05, -0.017924]
    orientation: [1.0, -9.6e-05, -0.000354, 9.6e-05]
    gripper_command: 0.08
    rest: [-0.483481, 0.52392, -0.070843, -2.249464, 0.096631, 2.773866, 0.152563]
    duration: 0.4
    spread: 0.000605
    instances: 27
    spreads: {world: 0.01915, start: 0.000605, teabag: 0.002379, cup: 0.034822, kettle: 0.027691, hand: 0.043431}
  aff44/m09:
    primitive: m09
    frame: kettle
    offset: [0.000438, -0.000867, 0.014166]
    orientation: [1.0, 7.0e-05, -0.000243, -7.7e-05]
    gripper_command: 0.08
    rest: [0.296213, 0.154192, 0.209867, -2.432873, -0.069168, 2.559863, 1.347005]
    duration: 1.16
    spread: 0.002723
    instances: 9
    spreads: {world: 0.047613, start: 0.014605, teabag: 0.072482, cup: 0.071587, kettle: 0.002723, hand: 0.042571}
  aff44/m12:
    primitive: m12
    frame: cup
    offset: [-0.002018, 0.109126, 0.126163]
    orientation: [1.0, 2.0e-05, -1.0e-06, -0.000771]
    gripper_command: 0.0
    rest: [0.099697, 0.123594, 0.065062, -2.310997, -0.012002, 2.434241, 0.958745]
    duration: 1.44
    spread: 0.001745
    instances: 5
    spreads: {world: 0.00987, start: 0.021899, teabag: 0.010948, cup: 0.001745, hand: 0.009877}
  aff50/m05:
    primitive: m05
    frame: start
    offset: [-8.9e-05, -8.0e-06, -0.009]
    orientation: [1.0, -0.000103, -0.000165, 2.5e-05]
    gripper_command: 0.010458
    rest: [-0.020866, 0.181258, 0.021164, -2.364369, -0.008925, 2.542753, 0.792966]
    duration: 0.26
    spread: 0.001167
    instances: 6
    spreads: {world: 0.032665, start: 0.001167, cup: 0.004625, kettle: 0.042423, hand: 0.069758}
  aff51/m10:
    primitive: m10
    frame: start
    offset: [3.7e-05, -7.4e-05, -0.000557]
    orientation: [1.0, 0.000217, -0.000174, -8.1e-05]
    gripper_command: 0.0
    rest: [0.267004, 0.138393, 0.191072, -2.460716, -0.049841, 2.595647, 1.285997]
    duration: 0.36
    spread: 0.000193
    instances: 3
    spreads: {world: 0.003047, start: 0.000193, teabag: 0.003551, cup: 0.003163, kettle: 0.001226, hand: 0.003149}
  aff52/m11:
    primitive: m11
    frame: start
    offset: [0.001028, -0.00212, 0.135007]
    orientation: [1.0, 0.000229, -0.00012, -6.1e-05]
    gripper_command: 0.0
    rest: [0.29715, 0.000142, 0.218589, -2.307137, 0.0003, 2.225225, 1.275093]
    duration: 0.96
    spread: 0.009156
    instances: 10
    spreads: {world: 0.042455, start: 0.009156, teabag: 0.078658, cup: 0.071643, hand: 0.062183}
  aff53/m14:
    primitive: m14
    frame: start
    offset: [-0.001168, 0.000338, 0.009441]
    orientation: [-0.796398, 9.4e-05, 0.00014, 0.604773]
    gripper_command: 0.0
    rest: [-0.427257, 0.344979, 0.068207, -2.002209, 1.09646, 1.5246, -0.030377]
    duration: 1.08
    spread: 0.000878
    instances: 4
    spreads: {world: 0.03775, start: 0.000878, teabag: 0.008691, cup: 0.004471, hand: 0.046179}
  aff54/m03:
    primitive: m03
    frame: start
    offset: [0.001156, 0.006287, 0.121902]
    orientation: [1.0, -0.000154, -0.00025, 0.000123]
    gripper_command: 0.0
    rest: [-0.46316, 0.231022, -0.090678, -2.294469, 0.036111, 2.520512, 0.206257]
    duration: 0.74
    spread: 0.00603
    instances: 12
    spreads: {world: 0.013494, start: 0.00603, cup: 0.029497, kettle: 0.027328, hand: 0.03473}
  aff56/m13:
    primitive: m13
    frame: start
    offset: [-3.9e-05, -0.123764, 0.072512]
    orientation: [-0.796786, 8.0e-06, -3.0e-06, 0.604262]
    gripper_command: 0.0
    rest: [-0.413455, 0.384514, 0.058733, -1.962641, 1.079977, 1.458884, -0.055269]
    duration: 2.32
    spread: 0.002936
    instances: 9
    spreads: {world: 0.053841, start: 0.002936, teabag: 0.01382, cup: 0.005957, hand: 0.054594}
  aff56/m14:
    primitive: m14
    frame: start
    offset: [-0.0014, -0.000478, 0.020539]
    orientation: [-0.813674, 9.0e-05, 0.000144, 0.581321]
    gripper_command: 0.0
    rest: [-0.384708, 0.34696, 0.08541, -1.968121, 1.096461, 1.590157, 0.002788]
    duration: 1.24
    spread: 0.001114
    instances: 3
    spreads: {world: 0.028815, start: 0.001114, teabag: 0.0088, cup: 0.006169, hand: 0.05294}
  aff57/m07:
    primitive: m07
    frame: start
    offset: [-0.001947, 0.003979, 0.032686]
    orientation: [1.0, -4.2e-05, -9.2e-05, 2.0e-06]
    gripper_command: 0.08
    rest: [-0.009192, 0.227722, 0.001341, -2.162725, -0.000447, 2.395778, 0.777959]
    duration: 0.64
    spread: 0.00162
    instances: 5
    spreads: {world: 0.032926, start: 0.00162, teabag: 0.012384, cup: 0.007493, kettle: 0.036843, hand: 0.05357}
  aff57/m11:
    primitive: m11
    frame: start
    offset: [0.001501, -0.002573, 0.13032]
    orientation: [1.0, 0.000252, -0.000108, -6.6e-05]
    gripper_command: 0.0
    rest: [0.304166, -0.005157, 0.21418, -2.22711, 0.002313, 2.225626, 1.30408]
    duration: 0.96
    spread: 0.008123
    instances: 12
    spreads: {world: 0.046689, start: 0.008123, teabag: 0.081778, cup: 0.061396, hand: 0.061804}
  aff58/m16:
    primitive: m16
    frame: world
    offset: [0.507638, 0.151944, 0.281813]
    orientation: [0.972537, -0.000415, -0.001611, -0.232744]
    gripper_command: 0.0
    rest: [0.009684, -0.026454, 0.151356, -2.261149, 0.598771, 2.216582, 0.570018]
    duration: 0.48
    spread: 0.007313
    instances: 6
    spreads: {world: 0.007313, start: 0.015319, teabag: 0.009594, cup: 0.007826, hand: 0.007313}
  aff58/m17:
    primitive: m17
    frame: cup
    offset: [-3.3e-05, 0.219538, 0.087597]
    orientation: [0.999994, 0.000106, -0.000185, -0.003504]
    gripper_command: 0.0
    rest: [0.234875, 0.226988, 0.147544, -2.296626, -0.044022, 2.520425, 1.199654]
    duration: 0.82
    spread: 0.000391
    instances: 8
    spreads: {world: 0.001294, start: 0.011038, teabag: 0.004388, cup: 0.000391, hand: 0.00151}
  aff60/m21:
    primitive: m21
    frame: start
    offset: [-0.00462, -0.215184, 0.003603]
    orientation: [1.0, -9.4e-05, -0.000142, 5.0e-06]
    gripper_command: 0.08
    rest: [-0.003179, 0.029377, -0.02947, -2.424609, 0.001448, 2.433274, 0.752173]
    duration: 1.2
    spread: 0.002228
    instances: 3
    spreads: {world: 0.009101, start: 0.002228, teabag: 0.010659, cup: 0.009074, kettle: 0.009705, hand: 0.009101}
  aff63/m13:
    primitive: m13
    frame: start
    offset: [-1.0e-06, -0.125038, 0.072462]
    orientation: [-0.792856, 1.6e-05, 2.0e-06, 0.609409]
    gripper_command: 0.0
    rest: [-0.379513, 0.371348, -0.095709, -2.01407, 1.083258, 1.464315, -0.119638]
    duration: 2.36
    spread: 0.002579
    instances: 11
    spreads: {world: 0.025635, start: 0.002579, teabag: 0.009669, cup: 0.004059, hand: 0.049849}
  aff65/m06:
    primitive: m06
    frame: start
    offset: [-3.8e-05, 7.8e-05, 0.000124]
    orientation: [1.0, -1.3e-05, -0.000112, 1.2e-05]
    gripper_command: 0.08
    rest: [-0.045476, 0.322736, -0.00188, -2.155656, 0.0009, 2.470169, 0.73735]
    duration: 0.32
    spread: 0.000314
    instances: 7
    spreads: {world: 0.008348, start: 0.000314, cup: 0.004218, kettle: 0.007297, hand: 0.008621}
  aff67/m01:
    primitive: m01
    frame: start
    offset: [0.000194, 0.001378, -0.013619]
    orientation: [1.0, -0.000101, -0.000259, 9.2e-05]
    gripper_command: 0.08
    rest: [-0.471841, 0.59266, -0.086271, -2.050309, 0.100895, 2.638552, 0.149958]
    duration: 0.44
    spread: 0.001501
    instances: 4
    spreads: {world: 0.004086, start: 0.001501, teabag: 0.003315, cup: 0.003365, kettle: 0.004086, hand: 0.003815}
  aff69/m02:
    primitive: m02
    frame: start
    offset: [-0.000279, -0.000644, -0.016828]
    orientation: [1.0, -9.6e-05, -0.00029, 9.2e-05]
    gripper_command: 0.0
    rest: [-0.511144, 0.574032, -0.038122, -2.162251, 0.051407, 2.735183, 0.194966]
    duration: 0.84
    spread: 0.001112
    instances: 4
    spreads: {world: 0.032843, start: 0.001112, teabag: 0.001731, cup: 0.023609, kettle: 0.078866, hand: 0.043978}
  aff70/m07:
    primitive: m07
    frame: start
    offset: [-0.004477, 0.007956, 0.033084]
    orientation: [1.0, -4.7e-05, -9.7e-05, 3.0e-06]
    gripper_command: 0.08
    rest: [-0.005326, 0.232663, 0.002595, -2.183094, -0.000883, 2.418698, 0.783362]
    duration: 0.7
    spread: 0.002725
    instances: 4
    spreads: {world: 0.017821, start: 0.002725, teabag: 0.005448, cup: 0.003306, kettle: 0.034347, hand: 0.031689}
  aff75/m19:
    primitive: m19
    frame: start
    offset: [5.5e-05, -9.0e-05, 0.018924]
    orientation: [1.0, 4.2e-05, -0.000154, -6.0e-05]
    gripper_command: 0.08
    rest: [0.321446, 0.244781, 0.150636, -2.209831, -0.052327, 2.450847, 1.278537]
    duration: 0.36
    spread: 0.001166
    instances: 3
    spreads: {world: 0.009386, start: 0.001166, teabag: 0.008085, cup: 0.002058, kettle: 0.010847, hand: 0.029847}
  aff75/m20:
    primitive: m20
    frame: world
    offset: [0.562213, 0.244683, 0.194392]
    orientation: [1.0, 5.5e-05, -6.1e-05, -8.7e-05]
    gripper_command: 0.08
    rest: [0.318259, 0.346952, 0.097579, -1.958394, -0.044331, 2.303728, 1.225077]
    duration: 0.28
    spread: 0.000453
    instances: 3
    spreads: {world: 0.000453, start: 0.005463, teabag: 0.000685, cup: 0.000503, kettle: 0.022167, hand: 0.000453}
  aff76/m02:
    primitive: m02
    frame: start
    offset: [-6.2e-05, -0.000587, -0.017049]
    orientation: [1.0, -9.8e-05, -0.000331, 9.6e-05]
    gripper_command: 0.0
    rest: [-0.516604, 0.548971, -0.036118, -2.213381, 0.049221, 2.761071, 0.187235]
    duration: 0.96
    spread: 0.000951
    instances: 3
    spreads: {world: 0.002153, start: 0.000951, teabag: 0.001208, cup: 0.002946, kettle: 0.002153, hand: 0.00219}
