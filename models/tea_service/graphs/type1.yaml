format: skilligent.letter-graph/1
name: 'type 1: the nominal order'
letters: {a: initial configuration, b: approach teabag, c: grasp teabag, d: deliver teabag, e: release
    teabag, f: approach kettle, g: grasp kettle, h: deliver kettle, i: tilt kettle, j: place kettle, k: release
    kettle, l: approach cup, m: grasp cup, n: deliver cup, o: release cup (goal configuration)}
mapping:
  b: [aff00/m00]
  c: [aff34/m01, aff02/m02]
  d: [aff03/m03, aff04/m04]
  e: [aff05/m05, aff06/m06]
  f: [aff07/m07, aff31/m08]
  g: [aff09/m09]
  h: [aff06/m10, aff11/m11, aff12/m12]
  i: [aff13/m13, aff14/m14]
  j: [aff15/m15, aff16/m16, aff12/m17]
  k: [aff17/m18, aff36/m19]
  l: [aff19/m20, aff16/m21]
  m: [aff12/m22, aff20/m23]
  n: [aff21/m24, aff22/m25, aff23/m26]
  o: [aff24/m27, aff25/m28]
mapping_method: each option of the model's nominal sequence takes the teacher label its primitive's segments
  carry most often (the truth segment holding each segment's middle sample); a letter stands for the options
  with its label, in nominal order (skilligent/graph_types.py)
goal: o
sequence: [b, c, d, e, f, g, h, i, j, k, l, m, n, o]
