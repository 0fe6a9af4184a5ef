format: skilligent.motivation-graph/1
nominal: [aff18/m30, aff34/m15, aff35/m16, aff36/m17, aff16/m18, aff50/m19, aff17/m20, aff64/m21, aff45/m31,
  aff40/m01, aff02/m02, aff44/m03, aff04/m04, aff05/m05, aff46/m06, aff07/m07, aff08/m08, aff09/m09, aff05/m10,
  aff10/m11, aff48/m12, aff12/m13, aff18/m22, aff05/m23, aff19/m24, aff20/m25, aff21/m26, aff22/m27, aff23/m28,
  aff24/m29, aff05/m34]
nodes:
- {id: aff01/m01, starts: 1, ends: 0, affordance: aff01, primitive: m01, model: affordances/aff01.yaml,
  pattern: 000-00-00+00000000000}
- {id: aff02/m02, starts: 0, ends: 0, affordance: aff02, primitive: m02, model: affordances/aff02.yaml,
  pattern: 0000000++000000000000}
- {id: aff03/m03, starts: 0, ends: 0, affordance: aff03, primitive: m03, model: affordances/aff03.yaml,
  pattern: +00+0000+-00000000000}
- {id: aff04/m04, starts: 0, ends: 0, affordance: aff04, primitive: m04, model: affordances/aff04.yaml,
  pattern: -00-00000-00000000000}
- {id: aff05/m05, starts: 0, ends: 0, affordance: aff05, primitive: m05, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff06/m06, starts: 0, ends: 0, affordance: aff06, primitive: m06, model: affordances/aff06.yaml,
  pattern: -00+0000--00000000000}
- {id: aff07/m07, starts: 0, ends: 0, affordance: aff07, primitive: m07, model: affordances/aff07.yaml,
  pattern: 00000000-000000000000}
- {id: aff08/m08, starts: 0, ends: 0, affordance: aff08, primitive: m08, model: affordances/aff08.yaml,
  pattern: +00+00000+00000000000}
- {id: aff09/m09, starts: 0, ends: 0, affordance: aff09, primitive: m09, model: affordances/aff09.yaml,
  pattern: +00-00000+00000000000}
- {id: aff05/m10, starts: 0, ends: 0, affordance: aff05, primitive: m10, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff10/m11, starts: 0, ends: 0, affordance: aff10, primitive: m11, model: affordances/aff10.yaml,
  pattern: 0000000--000000000000}
- {id: aff11/m12, starts: 0, ends: 0, affordance: aff11, primitive: m12, model: affordances/aff11.yaml,
  pattern: +00+00+00-00000000000}
- {id: aff12/m13, starts: 0, ends: 0, affordance: aff12, primitive: m13, model: affordances/aff12.yaml,
  pattern: -00-00+00-00000000000}
- {id: aff13/m14, starts: 0, ends: 0, affordance: aff13, primitive: m14, model: affordances/aff13.yaml,
  pattern: -00+00+00+00000000000}
- {id: aff05/m15, starts: 0, ends: 0, affordance: aff05, primitive: m15, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff14/m16, starts: 1, ends: 0, affordance: aff14, primitive: m16, model: affordances/aff14.yaml,
  pattern: -++000+00+00000000000}
- {id: aff15/m17, starts: 0, ends: 0, affordance: aff15, primitive: m17, model: affordances/aff15.yaml,
  pattern: 000+00-00-00000000000}
- {id: aff16/m18, starts: 0, ends: 0, affordance: aff16, primitive: m18, model: affordances/aff16.yaml,
  pattern: 000-00-00-00000000000}
- {id: aff05/m19, starts: 0, ends: 0, affordance: aff05, primitive: m19, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff17/m20, starts: 0, ends: 0, affordance: aff17, primitive: m20, model: affordances/aff17.yaml,
  pattern: +--000000000000000000}
- {id: aff18/m22, starts: 0, ends: 0, affordance: aff18, primitive: m22, model: affordances/aff18.yaml,
  pattern: -00-00+00+00000000000}
- {id: aff05/m23, starts: 0, ends: 0, affordance: aff05, primitive: m23, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff19/m24, starts: 0, ends: 0, affordance: aff19, primitive: m24, model: affordances/aff19.yaml,
  pattern: 0000+0000000000000000}
- {id: aff20/m25, starts: 0, ends: 0, affordance: aff20, primitive: m25, model: affordances/aff20.yaml,
  pattern: 00000+000000000000000}
- {id: aff21/m26, starts: 0, ends: 0, affordance: aff21, primitive: m26, model: affordances/aff21.yaml,
  pattern: 000+00+00-00000000000}
- {id: aff22/m27, starts: 0, ends: 0, affordance: aff22, primitive: m27, model: affordances/aff22.yaml,
  pattern: 000000-00-00000000000}
- {id: aff23/m28, starts: 0, ends: 0, affordance: aff23, primitive: m28, model: affordances/aff23.yaml,
  pattern: 0000--000000000000000}
- {id: aff24/m29, starts: 0, ends: 26, affordance: aff24, primitive: m29, model: affordances/aff24.yaml,
  pattern: +00+00+00+00000000000}
- {id: aff25/m00, starts: 4, ends: 0, affordance: aff25, primitive: m00, model: affordances/aff25.yaml,
  pattern: +00000-00+00000000000}
- {id: aff00/m01, starts: 0, ends: 0, affordance: aff00, primitive: m01, model: affordances/aff00.yaml,
  pattern: -00-00-00+00000000000}
- {id: aff26/m02, starts: 0, ends: 0, affordance: aff26, primitive: m02, model: affordances/aff26.yaml,
  pattern: 0000000+0000000000000}
- {id: aff00/m14, starts: 0, ends: 0, affordance: aff00, primitive: m14, model: affordances/aff00.yaml,
  pattern: -00-00-00+00000000000}
- {id: aff01/m19, starts: 0, ends: 0, affordance: aff01, primitive: m19, model: affordances/aff01.yaml,
  pattern: 000-00-00+00000000000}
- {id: aff11/m21, starts: 0, ends: 0, affordance: aff11, primitive: m21, model: affordances/aff11.yaml,
  pattern: +00+00+00-00000000000}
- {id: aff00/m22, starts: 0, ends: 0, affordance: aff00, primitive: m22, model: affordances/aff00.yaml,
  pattern: -00-00-00+00000000000}
- {id: aff29/m01, starts: 1, ends: 0, affordance: aff29, primitive: m01, model: affordances/aff29.yaml,
  pattern: -00-00-00000000000000}
- {id: aff30/m03, starts: 0, ends: 0, affordance: aff30, primitive: m03, model: affordances/aff30.yaml,
  pattern: +00+00000-00000000000}
- {id: aff31/m06, starts: 0, ends: 0, affordance: aff31, primitive: m06, model: affordances/aff31.yaml,
  pattern: -00+00+0--00000000000}
- {id: aff34/m15, starts: 0, ends: 0, affordance: aff34, primitive: m15, model: affordances/aff34.yaml,
  pattern: -00000+00+00000000000}
- {id: aff35/m16, starts: 0, ends: 0, affordance: aff35, primitive: m16, model: affordances/aff35.yaml,
  pattern: 0+0000000000000000000}
- {id: aff36/m17, starts: 0, ends: 0, affordance: aff36, primitive: m17, model: affordances/aff36.yaml,
  pattern: 00++00-00-00000000000}
- {id: aff24/m21, starts: 0, ends: 0, affordance: aff24, primitive: m21, model: affordances/aff24.yaml,
  pattern: +00+00+00+00000000000}
- {id: aff38/m26, starts: 0, ends: 0, affordance: aff38, primitive: m26, model: affordances/aff38.yaml,
  pattern: 000000+00-00000000000}
- {id: aff39/m00, starts: 7, ends: 0, affordance: aff39, primitive: m00, model: affordances/aff39.yaml,
  pattern: +00-00-00+00000000000}
- {id: aff40/m01, starts: 1, ends: 0, affordance: aff40, primitive: m01, model: affordances/aff40.yaml,
  pattern: -00-00-00-00000000000}
- {id: aff42/m24, starts: 0, ends: 0, affordance: aff42, primitive: m24, model: affordances/aff42.yaml,
  pattern: 0000++000000000000000}
- {id: aff18/m30, starts: 21, ends: 0, affordance: aff18, primitive: m30, model: affordances/aff18.yaml,
  pattern: -00-00+00+00000000000}
- {id: aff43/m17, starts: 0, ends: 0, affordance: aff43, primitive: m17, model: affordances/aff43.yaml,
  pattern: 00+000-00-00000000000}
- {id: aff44/m21, starts: 0, ends: 0, affordance: aff44, primitive: m21, model: affordances/aff44.yaml,
  pattern: +00+00000000000000000}
- {id: aff45/m31, starts: 0, ends: 0, affordance: aff45, primitive: m31, model: affordances/aff45.yaml,
  pattern: +00+00-00+00000000000}
- {id: aff46/m06, starts: 0, ends: 0, affordance: aff46, primitive: m06, model: affordances/aff46.yaml,
  pattern: +00+0000--00000000000}
- {id: aff47/m07, starts: 0, ends: 0, affordance: aff47, primitive: m07, model: affordances/aff47.yaml,
  pattern: +00+0000-000000000000}
- {id: aff33/m09, starts: 0, ends: 0, affordance: aff33, primitive: m09, model: affordances/aff33.yaml,
  pattern: -00-00000+00000000000}
- {id: aff05/m24, starts: 0, ends: 0, affordance: aff05, primitive: m24, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff19/m25, starts: 0, ends: 0, affordance: aff19, primitive: m25, model: affordances/aff19.yaml,
  pattern: 0000+0000000000000000}
- {id: aff20/m32, starts: 0, ends: 0, affordance: aff20, primitive: m32, model: affordances/aff20.yaml,
  pattern: 00000+000000000000000}
- {id: aff05/m33, starts: 0, ends: 0, affordance: aff05, primitive: m33, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff24/m34, starts: 0, ends: 6, affordance: aff24, primitive: m34, model: affordances/aff24.yaml,
  pattern: +00+00+00+00000000000}
- {id: aff44/m03, starts: 0, ends: 0, affordance: aff44, primitive: m03, model: affordances/aff44.yaml,
  pattern: +00+00000000000000000}
- {id: aff48/m12, starts: 0, ends: 0, affordance: aff48, primitive: m12, model: affordances/aff48.yaml,
  pattern: +00+00+00000000000000}
- {id: aff13/m13, starts: 0, ends: 0, affordance: aff13, primitive: m13, model: affordances/aff13.yaml,
  pattern: -00+00+00+00000000000}
- {id: aff49/m16, starts: 0, ends: 0, affordance: aff49, primitive: m16, model: affordances/aff49.yaml,
  pattern: 0++000000000000000000}
- {id: aff50/m19, starts: 0, ends: 0, affordance: aff50, primitive: m19, model: affordances/aff50.yaml,
  pattern: 000-00-00000000000000}
- {id: aff48/m21, starts: 0, ends: 0, affordance: aff48, primitive: m21, model: affordances/aff48.yaml,
  pattern: +00+00+00000000000000}
- {id: aff53/m03, starts: 0, ends: 0, affordance: aff53, primitive: m03, model: affordances/aff53.yaml,
  pattern: +00+0000+000000000000}
- {id: aff05/m25, starts: 0, ends: 0, affordance: aff05, primitive: m25, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff05/m32, starts: 0, ends: 0, affordance: aff05, primitive: m32, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff20/m33, starts: 0, ends: 0, affordance: aff20, primitive: m33, model: affordances/aff20.yaml,
  pattern: 00000+000000000000000}
- {id: aff05/m34, starts: 0, ends: 18, affordance: aff05, primitive: m34, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff13/m30, starts: 3, ends: 0, affordance: aff13, primitive: m30, model: affordances/aff13.yaml,
  pattern: -00+00+00+00000000000}
- {id: aff54/m16, starts: 0, ends: 0, affordance: aff54, primitive: m16, model: affordances/aff54.yaml,
  pattern: -+0000+00000000000000}
- {id: aff55/m02, starts: 0, ends: 0, affordance: aff55, primitive: m02, model: affordances/aff55.yaml,
  pattern: 000000-+0000000000000}
- {id: aff56/m11, starts: 0, ends: 0, affordance: aff56, primitive: m11, model: affordances/aff56.yaml,
  pattern: 000000---000000000000}
- {id: aff58/m15, starts: 0, ends: 0, affordance: aff58, primitive: m15, model: affordances/aff58.yaml,
  pattern: -00000+00000000000000}
- {id: aff63/m03, starts: 0, ends: 0, affordance: aff63, primitive: m03, model: affordances/aff63.yaml,
  pattern: +00+00+0+000000000000}
- {id: aff33/m22, starts: 0, ends: 0, affordance: aff33, primitive: m22, model: affordances/aff33.yaml,
  pattern: -00-00000+00000000000}
- {id: aff64/m21, starts: 0, ends: 0, affordance: aff64, primitive: m21, model: affordances/aff64.yaml,
  pattern: +00+00-00-00000000000}
- {id: aff65/m06, starts: 0, ends: 0, affordance: aff65, primitive: m06, model: affordances/aff65.yaml,
  pattern: +00+0000-+00000000000}
- {id: aff04/m09, starts: 0, ends: 0, affordance: aff04, primitive: m09, model: affordances/aff04.yaml,
  pattern: -00-00000-00000000000}
- {id: aff66/m11, starts: 0, ends: 0, affordance: aff66, primitive: m11, model: affordances/aff66.yaml,
  pattern: 000000+--000000000000}
- {id: aff18/m13, starts: 0, ends: 0, affordance: aff18, primitive: m13, model: affordances/aff18.yaml,
  pattern: -00-00+00+00000000000}
- {id: aff22/m33, starts: 0, ends: 0, affordance: aff22, primitive: m33, model: affordances/aff22.yaml,
  pattern: 000000-00-00000000000}
- {id: aff45/m00, starts: 4, ends: 0, affordance: aff45, primitive: m00, model: affordances/aff45.yaml,
  pattern: +00+00-00+00000000000}
- {id: aff67/m06, starts: 0, ends: 0, affordance: aff67, primitive: m06, model: affordances/aff67.yaml,
  pattern: -00+0000-+00000000000}
- {id: aff65/m07, starts: 0, ends: 0, affordance: aff65, primitive: m07, model: affordances/aff65.yaml,
  pattern: +00+0000-+00000000000}
- {id: aff68/m09, starts: 0, ends: 0, affordance: aff68, primitive: m09, model: affordances/aff68.yaml,
  pattern: +00-00000-00000000000}
- {id: aff70/m19, starts: 0, ends: 0, affordance: aff70, primitive: m19, model: affordances/aff70.yaml,
  pattern: 000-00000000000000000}
- {id: aff71/m21, starts: 0, ends: 0, affordance: aff71, primitive: m21, model: affordances/aff71.yaml,
  pattern: +00+00-00000000000000}
- {id: aff16/m27, starts: 0, ends: 0, affordance: aff16, primitive: m27, model: affordances/aff16.yaml,
  pattern: 000-00-00-00000000000}
- {id: aff08/m03, starts: 0, ends: 0, affordance: aff08, primitive: m03, model: affordances/aff08.yaml,
  pattern: +00+00000+00000000000}
- {id: aff72/m06, starts: 0, ends: 0, affordance: aff72, primitive: m06, model: affordances/aff72.yaml,
  pattern: +00+00+0-+00000000000}
- {id: aff75/m28, starts: 0, ends: 0, affordance: aff75, primitive: m28, model: affordances/aff75.yaml,
  pattern: -000--000000000000000}
- {id: aff04/m05, starts: 0, ends: 0, affordance: aff04, primitive: m05, model: affordances/aff04.yaml,
  pattern: -00-00000-00000000000}
- {id: aff76/m15, starts: 0, ends: 0, affordance: aff76, primitive: m15, model: affordances/aff76.yaml,
  pattern: '-00000000000000000000'}
- {id: aff78/m16, starts: 0, ends: 0, affordance: aff78, primitive: m16, model: affordances/aff78.yaml,
  pattern: -+0000000000000000000}
- {id: aff45/m21, starts: 0, ends: 0, affordance: aff45, primitive: m21, model: affordances/aff45.yaml,
  pattern: +00+00-00+00000000000}
- {id: aff57/m05, starts: 0, ends: 0, affordance: aff57, primitive: m05, model: affordances/aff57.yaml,
  pattern: -00-00000000000000000}
- {id: aff18/m14, starts: 0, ends: 0, affordance: aff18, primitive: m14, model: affordances/aff18.yaml,
  pattern: -00-00+00+00000000000}
- {id: aff84/m02, starts: 0, ends: 0, affordance: aff84, primitive: m02, model: affordances/aff84.yaml,
  pattern: 000000-++000000000000}
- {id: aff85/m26, starts: 0, ends: 0, affordance: aff85, primitive: m26, model: affordances/aff85.yaml,
  pattern: 00000-+00-00000000000}
- {id: aff15/m27, starts: 0, ends: 0, affordance: aff15, primitive: m27, model: affordances/aff15.yaml,
  pattern: 000+00-00-00000000000}
- {id: aff57/m09, starts: 0, ends: 0, affordance: aff57, primitive: m09, model: affordances/aff57.yaml,
  pattern: -00-00000000000000000}
- {id: aff28/m00, starts: 7, ends: 0, affordance: aff28, primitive: m00, model: affordances/aff28.yaml,
  pattern: +00-00-00-00000000000}
- {id: aff05/m04, starts: 0, ends: 0, affordance: aff05, primitive: m04, model: affordances/aff05.yaml,
  pattern: '000000000000000000000'}
- {id: aff94/m28, starts: 0, ends: 0, affordance: aff94, primitive: m28, model: affordances/aff94.yaml,
  pattern: 0000---00000000000000}
- {id: aff96/m16, starts: 0, ends: 0, affordance: aff96, primitive: m16, model: affordances/aff96.yaml,
  pattern: -+0000+00+00000000000}
- {id: aff47/m06, starts: 0, ends: 0, affordance: aff47, primitive: m06, model: affordances/aff47.yaml,
  pattern: +00+0000-000000000000}
- {id: aff29/m22, starts: 0, ends: 0, affordance: aff29, primitive: m22, model: affordances/aff29.yaml,
  pattern: -00-00-00000000000000}
edges:
- {from: aff01/m01, to: aff02/m02, count: 2, weight: 0.6666666666666666}
- {from: aff01/m01, to: aff26/m02, count: 1, weight: 0.3333333333333333}
- {from: aff02/m02, to: aff03/m03, count: 2, weight: 0.10526315789473684}
- {from: aff02/m02, to: aff30/m03, count: 5, weight: 0.2631578947368421}
- {from: aff02/m02, to: aff44/m03, count: 6, weight: 0.3157894736842105}
- {from: aff02/m02, to: aff63/m03, count: 1, weight: 0.05263157894736842}
- {from: aff02/m02, to: aff08/m03, count: 3, weight: 0.15789473684210525}
- {from: aff02/m02, to: aff04/m04, count: 2, weight: 0.10526315789473684}
- {from: aff03/m03, to: aff04/m04, count: 5, weight: 0.8333333333333334}
- {from: aff03/m03, to: aff57/m05, count: 1, weight: 0.16666666666666666}
- {from: aff04/m04, to: aff05/m05, count: 30, weight: 0.6818181818181818}
- {from: aff04/m04, to: aff04/m05, count: 4, weight: 0.09090909090909091}
- {from: aff04/m04, to: aff57/m05, count: 5, weight: 0.11363636363636363}
- {from: aff04/m04, to: aff31/m06, count: 1, weight: 0.022727272727272728}
- {from: aff04/m04, to: aff72/m06, count: 2, weight: 0.045454545454545456}
- {from: aff04/m04, to: aff67/m06, count: 1, weight: 0.022727272727272728}
- {from: aff04/m04, to: aff07/m07, count: 1, weight: 0.022727272727272728}
- {from: aff05/m05, to: aff06/m06, count: 5, weight: 0.16666666666666666}
- {from: aff05/m05, to: aff31/m06, count: 2, weight: 0.06666666666666667}
- {from: aff05/m05, to: aff46/m06, count: 7, weight: 0.23333333333333334}
- {from: aff05/m05, to: aff07/m07, count: 3, weight: 0.1}
- {from: aff05/m05, to: aff65/m06, count: 2, weight: 0.06666666666666667}
- {from: aff05/m05, to: aff67/m06, count: 4, weight: 0.13333333333333333}
- {from: aff05/m05, to: aff72/m06, count: 4, weight: 0.13333333333333333}
- {from: aff05/m05, to: aff47/m06, count: 3, weight: 0.1}
- {from: aff06/m06, to: aff07/m07, count: 10, weight: 1.0}
- {from: aff07/m07, to: aff08/m08, count: 43, weight: 1.0}
- {from: aff08/m08, to: aff09/m09, count: 16, weight: 0.32}
- {from: aff08/m08, to: aff33/m09, count: 14, weight: 0.28}
- {from: aff08/m08, to: aff04/m09, count: 8, weight: 0.16}
- {from: aff08/m08, to: aff68/m09, count: 7, weight: 0.14}
- {from: aff08/m08, to: aff57/m09, count: 3, weight: 0.06}
- {from: aff08/m08, to: aff05/m10, count: 2, weight: 0.04}
- {from: aff09/m09, to: aff05/m10, count: 13, weight: 0.8125}
- {from: aff09/m09, to: aff11/m12, count: 1, weight: 0.0625}
- {from: aff09/m09, to: aff48/m12, count: 2, weight: 0.125}
- {from: aff05/m10, to: aff10/m11, count: 18, weight: 0.8181818181818182}
- {from: aff05/m10, to: aff66/m11, count: 2, weight: 0.09090909090909091}
- {from: aff05/m10, to: aff56/m11, count: 2, weight: 0.09090909090909091}
- {from: aff10/m11, to: aff11/m12, count: 14, weight: 0.4375}
- {from: aff10/m11, to: aff48/m12, count: 18, weight: 0.5625}
- {from: aff11/m12, to: aff12/m13, count: 7, weight: 0.3684210526315789}
- {from: aff11/m12, to: aff00/m14, count: 2, weight: 0.10526315789473684}
- {from: aff11/m12, to: aff13/m13, count: 2, weight: 0.10526315789473684}
- {from: aff11/m12, to: aff18/m13, count: 7, weight: 0.3684210526315789}
- {from: aff11/m12, to: aff29/m22, count: 1, weight: 0.05263157894736842}
- {from: aff12/m13, to: aff13/m14, count: 1, weight: 0.043478260869565216}
- {from: aff12/m13, to: aff34/m15, count: 1, weight: 0.043478260869565216}
- {from: aff12/m13, to: aff18/m22, count: 8, weight: 0.34782608695652173}
- {from: aff12/m13, to: aff05/m23, count: 2, weight: 0.08695652173913043}
- {from: aff12/m13, to: aff05/m24, count: 1, weight: 0.043478260869565216}
- {from: aff12/m13, to: aff33/m22, count: 3, weight: 0.13043478260869565}
- {from: aff12/m13, to: aff00/m22, count: 6, weight: 0.2608695652173913}
- {from: aff12/m13, to: aff29/m22, count: 1, weight: 0.043478260869565216}
- {from: aff13/m14, to: aff05/m15, count: 3, weight: 0.3333333333333333}
- {from: aff13/m14, to: aff34/m15, count: 2, weight: 0.2222222222222222}
- {from: aff13/m14, to: aff76/m15, count: 2, weight: 0.2222222222222222}
- {from: aff13/m14, to: aff43/m17, count: 1, weight: 0.1111111111111111}
- {from: aff13/m14, to: aff58/m15, count: 1, weight: 0.1111111111111111}
- {from: aff05/m15, to: aff14/m16, count: 3, weight: 0.2727272727272727}
- {from: aff05/m15, to: aff54/m16, count: 2, weight: 0.18181818181818182}
- {from: aff05/m15, to: aff15/m17, count: 2, weight: 0.18181818181818182}
- {from: aff05/m15, to: aff78/m16, count: 1, weight: 0.09090909090909091}
- {from: aff05/m15, to: aff36/m17, count: 1, weight: 0.09090909090909091}
- {from: aff05/m15, to: aff96/m16, count: 2, weight: 0.18181818181818182}
- {from: aff14/m16, to: aff15/m17, count: 5, weight: 1.0}
- {from: aff15/m17, to: aff16/m18, count: 9, weight: 0.9}
- {from: aff15/m17, to: aff01/m19, count: 1, weight: 0.1}
- {from: aff16/m18, to: aff05/m19, count: 7, weight: 0.14583333333333334}
- {from: aff16/m18, to: aff17/m20, count: 1, weight: 0.020833333333333332}
- {from: aff16/m18, to: aff01/m19, count: 6, weight: 0.125}
- {from: aff16/m18, to: aff50/m19, count: 27, weight: 0.5625}
- {from: aff16/m18, to: aff70/m19, count: 7, weight: 0.14583333333333334}
- {from: aff05/m19, to: aff17/m20, count: 7, weight: 1.0}
- {from: aff17/m20, to: aff18/m22, count: 3, weight: 0.06}
- {from: aff17/m20, to: aff11/m21, count: 6, weight: 0.12}
- {from: aff17/m20, to: aff24/m21, count: 5, weight: 0.1}
- {from: aff17/m20, to: aff00/m22, count: 1, weight: 0.02}
- {from: aff17/m20, to: aff44/m21, count: 3, weight: 0.06}
- {from: aff17/m20, to: aff48/m21, count: 10, weight: 0.2}
- {from: aff17/m20, to: aff64/m21, count: 11, weight: 0.22}
- {from: aff17/m20, to: aff71/m21, count: 5, weight: 0.1}
- {from: aff17/m20, to: aff45/m21, count: 3, weight: 0.06}
- {from: aff17/m20, to: aff05/m23, count: 2, weight: 0.04}
- {from: aff17/m20, to: aff29/m22, count: 1, weight: 0.02}
- {from: aff18/m22, to: aff05/m23, count: 16, weight: 0.8888888888888888}
- {from: aff18/m22, to: aff42/m24, count: 1, weight: 0.05555555555555555}
- {from: aff18/m22, to: aff19/m24, count: 1, weight: 0.05555555555555555}
- {from: aff05/m23, to: aff19/m24, count: 32, weight: 0.7272727272727273}
- {from: aff05/m23, to: aff42/m24, count: 5, weight: 0.11363636363636363}
- {from: aff05/m23, to: aff05/m24, count: 4, weight: 0.09090909090909091}
- {from: aff05/m23, to: aff20/m25, count: 1, weight: 0.022727272727272728}
- {from: aff05/m23, to: aff05/m25, count: 1, weight: 0.022727272727272728}
- {from: aff05/m23, to: aff05/m32, count: 1, weight: 0.022727272727272728}
- {from: aff19/m24, to: aff20/m25, count: 27, weight: 0.7714285714285715}
- {from: aff19/m24, to: aff05/m25, count: 8, weight: 0.22857142857142856}
- {from: aff20/m25, to: aff21/m26, count: 12, weight: 0.41379310344827586}
- {from: aff20/m25, to: aff38/m26, count: 10, weight: 0.3448275862068966}
- {from: aff20/m25, to: aff22/m27, count: 1, weight: 0.034482758620689655}
- {from: aff20/m25, to: aff05/m32, count: 6, weight: 0.20689655172413793}
- {from: aff21/m26, to: aff22/m27, count: 24, weight: 0.8888888888888888}
- {from: aff21/m26, to: aff16/m27, count: 3, weight: 0.1111111111111111}
- {from: aff22/m27, to: aff23/m28, count: 29, weight: 0.7435897435897436}
- {from: aff22/m27, to: aff75/m28, count: 4, weight: 0.10256410256410256}
- {from: aff22/m27, to: aff24/m29, count: 3, weight: 0.07692307692307693}
- {from: aff22/m27, to: aff94/m28, count: 3, weight: 0.07692307692307693}
- {from: aff23/m28, to: aff24/m29, count: 35, weight: 1.0}
- {from: aff24/m29, to: aff24/m34, count: 4, weight: 0.19047619047619047}
- {from: aff24/m29, to: aff05/m34, count: 17, weight: 0.8095238095238095}
- {from: aff25/m00, to: aff00/m01, count: 1, weight: 0.25}
- {from: aff25/m00, to: aff29/m01, count: 1, weight: 0.25}
- {from: aff25/m00, to: aff01/m01, count: 1, weight: 0.25}
- {from: aff25/m00, to: aff40/m01, count: 1, weight: 0.25}
- {from: aff00/m01, to: aff26/m02, count: 5, weight: 0.45454545454545453}
- {from: aff00/m01, to: aff84/m02, count: 2, weight: 0.18181818181818182}
- {from: aff00/m01, to: aff55/m02, count: 1, weight: 0.09090909090909091}
- {from: aff00/m01, to: aff02/m02, count: 3, weight: 0.2727272727272727}
- {from: aff26/m02, to: aff03/m03, count: 3, weight: 0.21428571428571427}
- {from: aff26/m02, to: aff53/m03, count: 9, weight: 0.6428571428571429}
- {from: aff26/m02, to: aff63/m03, count: 1, weight: 0.07142857142857142}
- {from: aff26/m02, to: aff04/m04, count: 1, weight: 0.07142857142857142}
- {from: aff00/m14, to: aff05/m15, count: 2, weight: 0.5}
- {from: aff00/m14, to: aff34/m15, count: 2, weight: 0.5}
- {from: aff01/m19, to: aff17/m20, count: 8, weight: 1.0}
- {from: aff11/m21, to: aff00/m22, count: 3, weight: 0.5}
- {from: aff11/m21, to: aff33/m22, count: 1, weight: 0.16666666666666666}
- {from: aff11/m21, to: aff45/m31, count: 1, weight: 0.16666666666666666}
- {from: aff11/m21, to: aff18/m22, count: 1, weight: 0.16666666666666666}
- {from: aff00/m22, to: aff05/m23, count: 16, weight: 0.8888888888888888}
- {from: aff00/m22, to: aff42/m24, count: 1, weight: 0.05555555555555555}
- {from: aff00/m22, to: aff19/m24, count: 1, weight: 0.05555555555555555}
- {from: aff29/m01, to: aff02/m02, count: 4, weight: 0.5}
- {from: aff29/m01, to: aff53/m03, count: 1, weight: 0.125}
- {from: aff29/m01, to: aff84/m02, count: 2, weight: 0.25}
- {from: aff29/m01, to: aff26/m02, count: 1, weight: 0.125}
- {from: aff30/m03, to: aff04/m04, count: 7, weight: 1.0}
- {from: aff31/m06, to: aff07/m07, count: 4, weight: 1.0}
- {from: aff34/m15, to: aff35/m16, count: 10, weight: 0.7692307692307693}
- {from: aff34/m15, to: aff49/m16, count: 3, weight: 0.23076923076923078}
- {from: aff35/m16, to: aff36/m17, count: 12, weight: 0.5217391304347826}
- {from: aff35/m16, to: aff43/m17, count: 11, weight: 0.4782608695652174}
- {from: aff36/m17, to: aff16/m18, count: 18, weight: 0.9473684210526315}
- {from: aff36/m17, to: aff01/m19, count: 1, weight: 0.05263157894736842}
- {from: aff24/m21, to: aff00/m22, count: 5, weight: 1.0}
- {from: aff38/m26, to: aff22/m27, count: 12, weight: 0.6666666666666666}
- {from: aff38/m26, to: aff24/m34, count: 1, weight: 0.05555555555555555}
- {from: aff38/m26, to: aff75/m28, count: 1, weight: 0.05555555555555555}
- {from: aff38/m26, to: aff15/m27, count: 2, weight: 0.1111111111111111}
- {from: aff38/m26, to: aff23/m28, count: 1, weight: 0.05555555555555555}
- {from: aff38/m26, to: aff05/m34, count: 1, weight: 0.05555555555555555}
- {from: aff39/m00, to: aff40/m01, count: 5, weight: 0.7142857142857143}
- {from: aff39/m00, to: aff29/m01, count: 1, weight: 0.14285714285714285}
- {from: aff39/m00, to: aff00/m01, count: 1, weight: 0.14285714285714285}
- {from: aff40/m01, to: aff26/m02, count: 7, weight: 0.30434782608695654}
- {from: aff40/m01, to: aff02/m02, count: 7, weight: 0.30434782608695654}
- {from: aff40/m01, to: aff55/m02, count: 3, weight: 0.13043478260869565}
- {from: aff40/m01, to: aff44/m03, count: 1, weight: 0.043478260869565216}
- {from: aff40/m01, to: aff53/m03, count: 1, weight: 0.043478260869565216}
- {from: aff40/m01, to: aff84/m02, count: 4, weight: 0.17391304347826086}
- {from: aff42/m24, to: aff20/m25, count: 1, weight: 0.14285714285714285}
- {from: aff42/m24, to: aff05/m25, count: 4, weight: 0.5714285714285714}
- {from: aff42/m24, to: aff20/m32, count: 2, weight: 0.2857142857142857}
- {from: aff18/m30, to: aff34/m15, count: 5, weight: 0.23809523809523808}
- {from: aff18/m30, to: aff58/m15, count: 3, weight: 0.14285714285714285}
- {from: aff18/m30, to: aff54/m16, count: 1, weight: 0.047619047619047616}
- {from: aff18/m30, to: aff05/m15, count: 3, weight: 0.14285714285714285}
- {from: aff18/m30, to: aff36/m17, count: 1, weight: 0.047619047619047616}
- {from: aff18/m30, to: aff76/m15, count: 5, weight: 0.23809523809523808}
- {from: aff18/m30, to: aff43/m17, count: 1, weight: 0.047619047619047616}
- {from: aff18/m30, to: aff96/m16, count: 1, weight: 0.047619047619047616}
- {from: aff18/m30, to: aff35/m16, count: 1, weight: 0.047619047619047616}
- {from: aff43/m17, to: aff16/m18, count: 20, weight: 1.0}
- {from: aff44/m21, to: aff45/m31, count: 3, weight: 1.0}
- {from: aff45/m31, to: aff40/m01, count: 12, weight: 0.48}
- {from: aff45/m31, to: aff00/m01, count: 7, weight: 0.28}
- {from: aff45/m31, to: aff02/m02, count: 2, weight: 0.08}
- {from: aff45/m31, to: aff29/m01, count: 3, weight: 0.12}
- {from: aff45/m31, to: aff84/m02, count: 1, weight: 0.04}
- {from: aff46/m06, to: aff47/m07, count: 1, weight: 0.1}
- {from: aff46/m06, to: aff07/m07, count: 8, weight: 0.8}
- {from: aff46/m06, to: aff65/m07, count: 1, weight: 0.1}
- {from: aff47/m07, to: aff08/m08, count: 3, weight: 1.0}
- {from: aff33/m09, to: aff10/m11, count: 11, weight: 0.7857142857142857}
- {from: aff33/m09, to: aff56/m11, count: 1, weight: 0.07142857142857142}
- {from: aff33/m09, to: aff66/m11, count: 2, weight: 0.14285714285714285}
- {from: aff05/m24, to: aff19/m25, count: 3, weight: 0.6}
- {from: aff05/m24, to: aff05/m25, count: 1, weight: 0.2}
- {from: aff05/m24, to: aff05/m32, count: 1, weight: 0.2}
- {from: aff19/m25, to: aff20/m32, count: 2, weight: 0.6666666666666666}
- {from: aff19/m25, to: aff05/m32, count: 1, weight: 0.3333333333333333}
- {from: aff20/m32, to: aff05/m33, count: 4, weight: 0.5}
- {from: aff20/m32, to: aff22/m33, count: 1, weight: 0.125}
- {from: aff20/m32, to: aff21/m26, count: 2, weight: 0.25}
- {from: aff20/m32, to: aff38/m26, count: 1, weight: 0.125}
- {from: aff05/m33, to: aff21/m26, count: 6, weight: 0.6666666666666666}
- {from: aff05/m33, to: aff38/m26, count: 3, weight: 0.3333333333333333}
- {from: aff44/m03, to: aff04/m04, count: 9, weight: 0.75}
- {from: aff44/m03, to: aff05/m04, count: 3, weight: 0.25}
- {from: aff48/m12, to: aff13/m13, count: 12, weight: 0.3870967741935484}
- {from: aff48/m12, to: aff12/m13, count: 16, weight: 0.5161290322580645}
- {from: aff48/m12, to: aff18/m13, count: 1, weight: 0.03225806451612903}
- {from: aff48/m12, to: aff00/m22, count: 1, weight: 0.03225806451612903}
- {from: aff48/m12, to: aff13/m14, count: 1, weight: 0.03225806451612903}
- {from: aff13/m13, to: aff13/m14, count: 6, weight: 0.42857142857142855}
- {from: aff13/m13, to: aff05/m15, count: 1, weight: 0.07142857142857142}
- {from: aff13/m13, to: aff18/m14, count: 4, weight: 0.2857142857142857}
- {from: aff13/m13, to: aff76/m15, count: 2, weight: 0.14285714285714285}
- {from: aff13/m13, to: aff58/m15, count: 1, weight: 0.07142857142857142}
- {from: aff49/m16, to: aff16/m18, count: 1, weight: 0.25}
- {from: aff49/m16, to: aff15/m17, count: 3, weight: 0.75}
- {from: aff50/m19, to: aff17/m20, count: 27, weight: 1.0}
- {from: aff48/m21, to: aff45/m31, count: 7, weight: 0.7}
- {from: aff48/m21, to: aff33/m22, count: 1, weight: 0.1}
- {from: aff48/m21, to: aff00/m22, count: 2, weight: 0.2}
- {from: aff53/m03, to: aff04/m04, count: 12, weight: 0.8571428571428571}
- {from: aff53/m03, to: aff04/m05, count: 1, weight: 0.07142857142857142}
- {from: aff53/m03, to: aff05/m04, count: 1, weight: 0.07142857142857142}
- {from: aff05/m25, to: aff05/m32, count: 8, weight: 0.5714285714285714}
- {from: aff05/m25, to: aff20/m32, count: 4, weight: 0.2857142857142857}
- {from: aff05/m25, to: aff38/m26, count: 1, weight: 0.07142857142857142}
- {from: aff05/m25, to: aff21/m26, count: 1, weight: 0.07142857142857142}
- {from: aff05/m32, to: aff20/m33, count: 7, weight: 0.4117647058823529}
- {from: aff05/m32, to: aff05/m33, count: 5, weight: 0.29411764705882354}
- {from: aff05/m32, to: aff22/m33, count: 4, weight: 0.23529411764705882}
- {from: aff05/m32, to: aff85/m26, count: 1, weight: 0.058823529411764705}
- {from: aff20/m33, to: aff21/m26, count: 2, weight: 0.2857142857142857}
- {from: aff20/m33, to: aff38/m26, count: 2, weight: 0.2857142857142857}
- {from: aff20/m33, to: aff22/m27, count: 1, weight: 0.14285714285714285}
- {from: aff20/m33, to: aff85/m26, count: 2, weight: 0.2857142857142857}
- {from: aff13/m30, to: aff05/m15, count: 1, weight: 0.3333333333333333}
- {from: aff13/m30, to: aff58/m15, count: 1, weight: 0.3333333333333333}
- {from: aff13/m30, to: aff34/m15, count: 1, weight: 0.3333333333333333}
- {from: aff54/m16, to: aff43/m17, count: 3, weight: 1.0}
- {from: aff55/m02, to: aff53/m03, count: 3, weight: 0.75}
- {from: aff55/m02, to: aff63/m03, count: 1, weight: 0.25}
- {from: aff56/m11, to: aff48/m12, count: 3, weight: 0.6}
- {from: aff56/m11, to: aff11/m12, count: 2, weight: 0.4}
- {from: aff58/m15, to: aff35/m16, count: 6, weight: 1.0}
- {from: aff63/m03, to: aff04/m04, count: 3, weight: 1.0}
- {from: aff33/m22, to: aff05/m23, count: 4, weight: 0.8}
- {from: aff33/m22, to: aff19/m24, count: 1, weight: 0.2}
- {from: aff64/m21, to: aff45/m31, count: 7, weight: 0.6363636363636364}
- {from: aff64/m21, to: aff18/m22, count: 4, weight: 0.36363636363636365}
- {from: aff65/m06, to: aff07/m07, count: 3, weight: 0.75}
- {from: aff65/m06, to: aff65/m07, count: 1, weight: 0.25}
- {from: aff04/m09, to: aff66/m11, count: 4, weight: 0.5}
- {from: aff04/m09, to: aff10/m11, count: 3, weight: 0.375}
- {from: aff04/m09, to: aff56/m11, count: 1, weight: 0.125}
- {from: aff66/m11, to: aff48/m12, count: 8, weight: 0.8}
- {from: aff66/m11, to: aff11/m12, count: 2, weight: 0.2}
- {from: aff18/m13, to: aff05/m23, count: 1, weight: 0.125}
- {from: aff18/m13, to: aff13/m14, count: 1, weight: 0.125}
- {from: aff18/m13, to: aff18/m14, count: 2, weight: 0.25}
- {from: aff18/m13, to: aff00/m14, count: 2, weight: 0.25}
- {from: aff18/m13, to: aff96/m16, count: 1, weight: 0.125}
- {from: aff18/m13, to: aff18/m22, count: 1, weight: 0.125}
- {from: aff22/m33, to: aff21/m26, count: 4, weight: 0.8}
- {from: aff22/m33, to: aff38/m26, count: 1, weight: 0.2}
- {from: aff45/m00, to: aff40/m01, count: 3, weight: 0.75}
- {from: aff45/m00, to: aff00/m01, count: 1, weight: 0.25}
- {from: aff67/m06, to: aff65/m07, count: 2, weight: 0.25}
- {from: aff67/m06, to: aff07/m07, count: 5, weight: 0.625}
- {from: aff67/m06, to: aff47/m07, count: 1, weight: 0.125}
- {from: aff65/m07, to: aff08/m08, count: 4, weight: 1.0}
- {from: aff68/m09, to: aff05/m10, count: 7, weight: 1.0}
- {from: aff70/m19, to: aff17/m20, count: 7, weight: 1.0}
- {from: aff71/m21, to: aff18/m22, count: 1, weight: 0.2}
- {from: aff71/m21, to: aff45/m31, count: 4, weight: 0.8}
- {from: aff16/m27, to: aff23/m28, count: 3, weight: 1.0}
- {from: aff08/m03, to: aff04/m04, count: 4, weight: 1.0}
- {from: aff72/m06, to: aff07/m07, count: 6, weight: 0.8571428571428571}
- {from: aff72/m06, to: aff47/m07, count: 1, weight: 0.14285714285714285}
- {from: aff75/m28, to: aff24/m29, count: 6, weight: 0.8571428571428571}
- {from: aff75/m28, to: aff24/m34, count: 1, weight: 0.14285714285714285}
- {from: aff04/m05, to: aff06/m06, count: 5, weight: 0.5555555555555556}
- {from: aff04/m05, to: aff46/m06, count: 2, weight: 0.2222222222222222}
- {from: aff04/m05, to: aff67/m06, count: 1, weight: 0.1111111111111111}
- {from: aff04/m05, to: aff31/m06, count: 1, weight: 0.1111111111111111}
- {from: aff76/m15, to: aff35/m16, count: 6, weight: 0.5454545454545454}
- {from: aff76/m15, to: aff78/m16, count: 4, weight: 0.36363636363636365}
- {from: aff76/m15, to: aff49/m16, count: 1, weight: 0.09090909090909091}
- {from: aff78/m16, to: aff43/m17, count: 3, weight: 0.6}
- {from: aff78/m16, to: aff36/m17, count: 2, weight: 0.4}
- {from: aff45/m21, to: aff45/m31, count: 3, weight: 1.0}
- {from: aff57/m05, to: aff46/m06, count: 1, weight: 0.16666666666666666}
- {from: aff57/m05, to: aff67/m06, count: 2, weight: 0.3333333333333333}
- {from: aff57/m05, to: aff72/m06, count: 1, weight: 0.16666666666666666}
- {from: aff57/m05, to: aff65/m06, count: 2, weight: 0.3333333333333333}
- {from: aff18/m14, to: aff76/m15, count: 2, weight: 0.3333333333333333}
- {from: aff18/m14, to: aff14/m16, count: 1, weight: 0.16666666666666666}
- {from: aff18/m14, to: aff34/m15, count: 2, weight: 0.3333333333333333}
- {from: aff18/m14, to: aff05/m15, count: 1, weight: 0.16666666666666666}
- {from: aff84/m02, to: aff44/m03, count: 4, weight: 0.4444444444444444}
- {from: aff84/m02, to: aff08/m03, count: 1, weight: 0.1111111111111111}
- {from: aff84/m02, to: aff04/m04, count: 1, weight: 0.1111111111111111}
- {from: aff84/m02, to: aff03/m03, count: 1, weight: 0.1111111111111111}
- {from: aff84/m02, to: aff30/m03, count: 2, weight: 0.2222222222222222}
- {from: aff85/m26, to: aff15/m27, count: 1, weight: 0.3333333333333333}
- {from: aff85/m26, to: aff75/m28, count: 1, weight: 0.3333333333333333}
- {from: aff85/m26, to: aff22/m27, count: 1, weight: 0.3333333333333333}
- {from: aff15/m27, to: aff75/m28, count: 1, weight: 0.3333333333333333}
- {from: aff15/m27, to: aff23/m28, count: 2, weight: 0.6666666666666666}
- {from: aff57/m09, to: aff66/m11, count: 2, weight: 0.6666666666666666}
- {from: aff57/m09, to: aff56/m11, count: 1, weight: 0.3333333333333333}
- {from: aff28/m00, to: aff02/m02, count: 1, weight: 0.14285714285714285}
- {from: aff28/m00, to: aff44/m03, count: 1, weight: 0.14285714285714285}
- {from: aff28/m00, to: aff29/m01, count: 2, weight: 0.2857142857142857}
- {from: aff28/m00, to: aff40/m01, count: 1, weight: 0.14285714285714285}
- {from: aff28/m00, to: aff00/m01, count: 1, weight: 0.14285714285714285}
- {from: aff28/m00, to: aff01/m01, count: 1, weight: 0.14285714285714285}
- {from: aff05/m04, to: aff04/m05, count: 4, weight: 1.0}
- {from: aff94/m28, to: aff24/m29, count: 3, weight: 1.0}
- {from: aff96/m16, to: aff36/m17, count: 3, weight: 0.75}
- {from: aff96/m16, to: aff43/m17, count: 1, weight: 0.25}
- {from: aff47/m06, to: aff07/m07, count: 3, weight: 1.0}
- {from: aff29/m22, to: aff05/m23, count: 3, weight: 1.0}
