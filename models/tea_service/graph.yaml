format: skilligent.motivation-graph/1
nominal: [aff00/m00, aff34/m01, aff02/m02, aff03/m03, aff04/m04, aff05/m05, aff06/m06, aff07/m07, aff31/m08,
  aff09/m09, aff06/m10, aff11/m11, aff12/m12, aff13/m13, aff14/m14, aff15/m15, aff16/m16, aff12/m17, aff17/m18,
  aff36/m19, aff19/m20, aff16/m21, aff12/m22, aff20/m23, aff21/m24, aff22/m25, aff23/m26, aff24/m27, aff25/m28]
nodes:
- {id: aff00/m00, starts: 45, ends: 0, affordance: aff00, primitive: m00, model: affordances/aff00.yaml,
  pattern: -00-00+00+00000000}
- {id: aff01/m01, starts: 0, ends: 0, affordance: aff01, primitive: m01, model: affordances/aff01.yaml,
  pattern: -00000000+00000000}
- {id: aff02/m02, starts: 0, ends: 0, affordance: aff02, primitive: m02, model: affordances/aff02.yaml,
  pattern: 0+0000000000000000}
- {id: aff03/m03, starts: 0, ends: 0, affordance: aff03, primitive: m03, model: affordances/aff03.yaml,
  pattern: 00+000-00-00000000}
- {id: aff04/m04, starts: 0, ends: 0, affordance: aff04, primitive: m04, model: affordances/aff04.yaml,
  pattern: 000-00-00-00000000}
- {id: aff05/m05, starts: 0, ends: 0, affordance: aff05, primitive: m05, model: affordances/aff05.yaml,
  pattern: +--000000000000000}
- {id: aff06/m06, starts: 0, ends: 0, affordance: aff06, primitive: m06, model: affordances/aff06.yaml,
  pattern: +00+00000000000000}
- {id: aff07/m07, starts: 0, ends: 0, affordance: aff07, primitive: m07, model: affordances/aff07.yaml,
  pattern: +00+00-00+00000000}
- {id: aff08/m08, starts: 0, ends: 0, affordance: aff08, primitive: m08, model: affordances/aff08.yaml,
  pattern: -00-00-00+00000000}
- {id: aff09/m09, starts: 0, ends: 0, affordance: aff09, primitive: m09, model: affordances/aff09.yaml,
  pattern: 0000000++000000000}
- {id: aff10/m10, starts: 0, ends: 0, affordance: aff10, primitive: m10, model: affordances/aff10.yaml,
  pattern: +00+00000-00000000}
- {id: aff11/m11, starts: 0, ends: 0, affordance: aff11, primitive: m11, model: affordances/aff11.yaml,
  pattern: -00-00000-00000000}
- {id: aff12/m12, starts: 0, ends: 0, affordance: aff12, primitive: m12, model: affordances/aff12.yaml,
  pattern: '000000000000000000'}
- {id: aff13/m13, starts: 0, ends: 0, affordance: aff13, primitive: m13, model: affordances/aff13.yaml,
  pattern: +00+0000--00000000}
- {id: aff14/m14, starts: 0, ends: 0, affordance: aff14, primitive: m14, model: affordances/aff14.yaml,
  pattern: 00000000-000000000}
- {id: aff15/m15, starts: 0, ends: 0, affordance: aff15, primitive: m15, model: affordances/aff15.yaml,
  pattern: +00+00000+00000000}
- {id: aff16/m16, starts: 0, ends: 0, affordance: aff16, primitive: m16, model: affordances/aff16.yaml,
  pattern: -00-00000+00000000}
- {id: aff12/m17, starts: 0, ends: 0, affordance: aff12, primitive: m17, model: affordances/aff12.yaml,
  pattern: '000000000000000000'}
- {id: aff17/m18, starts: 0, ends: 0, affordance: aff17, primitive: m18, model: affordances/aff17.yaml,
  pattern: 0000000--000000000}
- {id: aff18/m19, starts: 0, ends: 0, affordance: aff18, primitive: m19, model: affordances/aff18.yaml,
  pattern: +00+00+00-00000000}
- {id: aff19/m20, starts: 0, ends: 0, affordance: aff19, primitive: m20, model: affordances/aff19.yaml,
  pattern: -00-00+00-00000000}
- {id: aff00/m21, starts: 0, ends: 0, affordance: aff00, primitive: m21, model: affordances/aff00.yaml,
  pattern: -00-00+00+00000000}
- {id: aff12/m22, starts: 0, ends: 0, affordance: aff12, primitive: m22, model: affordances/aff12.yaml,
  pattern: '000000000000000000'}
- {id: aff20/m23, starts: 0, ends: 0, affordance: aff20, primitive: m23, model: affordances/aff20.yaml,
  pattern: 0000+0000000000000}
- {id: aff21/m24, starts: 0, ends: 0, affordance: aff21, primitive: m24, model: affordances/aff21.yaml,
  pattern: 00000+000000000000}
- {id: aff22/m25, starts: 0, ends: 0, affordance: aff22, primitive: m25, model: affordances/aff22.yaml,
  pattern: 000000+00-00000000}
- {id: aff23/m26, starts: 0, ends: 0, affordance: aff23, primitive: m26, model: affordances/aff23.yaml,
  pattern: 000000-00-00000000}
- {id: aff24/m27, starts: 0, ends: 0, affordance: aff24, primitive: m27, model: affordances/aff24.yaml,
  pattern: 0000--000000000000}
- {id: aff25/m28, starts: 0, ends: 50, affordance: aff25, primitive: m28, model: affordances/aff25.yaml,
  pattern: +00+00+00+00000000}
- {id: aff26/m03, starts: 0, ends: 0, affordance: aff26, primitive: m03, model: affordances/aff26.yaml,
  pattern: 00++00-00-00000000}
- {id: aff27/m09, starts: 0, ends: 0, affordance: aff27, primitive: m09, model: affordances/aff27.yaml,
  pattern: 0000000+0000000000}
- {id: aff28/m10, starts: 0, ends: 0, affordance: aff28, primitive: m10, model: affordances/aff28.yaml,
  pattern: +00+0000+-00000000}
- {id: aff16/m21, starts: 0, ends: 0, affordance: aff16, primitive: m21, model: affordances/aff16.yaml,
  pattern: -00-00000+00000000}
- {id: aff29/m02, starts: 0, ends: 0, affordance: aff29, primitive: m02, model: affordances/aff29.yaml,
  pattern: 0++000000000000000}
- {id: aff30/m03, starts: 0, ends: 0, affordance: aff30, primitive: m03, model: affordances/aff30.yaml,
  pattern: 000+00-00-00000000}
- {id: aff31/m08, starts: 0, ends: 0, affordance: aff31, primitive: m08, model: affordances/aff31.yaml,
  pattern: -00-00-00000000000}
- {id: aff32/m23, starts: 0, ends: 0, affordance: aff32, primitive: m23, model: affordances/aff32.yaml,
  pattern: 0000++000000000000}
- {id: aff12/m24, starts: 0, ends: 0, affordance: aff12, primitive: m24, model: affordances/aff12.yaml,
  pattern: '000000000000000000'}
- {id: aff33/m00, starts: 4, ends: 0, affordance: aff33, primitive: m00, model: affordances/aff33.yaml,
  pattern: -00+00+00+00000000}
- {id: aff34/m01, starts: 1, ends: 0, affordance: aff34, primitive: m01, model: affordances/aff34.yaml,
  pattern: '-00000000000000000'}
- {id: aff23/m03, starts: 0, ends: 0, affordance: aff23, primitive: m03, model: affordances/aff23.yaml,
  pattern: 000000-00-00000000}
- {id: aff06/m10, starts: 0, ends: 0, affordance: aff06, primitive: m10, model: affordances/aff06.yaml,
  pattern: +00+00000000000000}
- {id: aff35/m17, starts: 0, ends: 0, affordance: aff35, primitive: m17, model: affordances/aff35.yaml,
  pattern: -00-00000000000000}
- {id: aff36/m19, starts: 0, ends: 0, affordance: aff36, primitive: m19, model: affordances/aff36.yaml,
  pattern: +00+00+00000000000}
- {id: aff38/m08, starts: 0, ends: 0, affordance: aff38, primitive: m08, model: affordances/aff38.yaml,
  pattern: -00-00-00-00000000}
- {id: aff39/m10, starts: 0, ends: 0, affordance: aff39, primitive: m10, model: affordances/aff39.yaml,
  pattern: +00+0000+000000000}
- {id: aff40/m14, starts: 0, ends: 0, affordance: aff40, primitive: m14, model: affordances/aff40.yaml,
  pattern: +00+0000-000000000}
- {id: aff41/m18, starts: 0, ends: 0, affordance: aff41, primitive: m18, model: affordances/aff41.yaml,
  pattern: 000000+--000000000}
- {id: aff42/m25, starts: 0, ends: 0, affordance: aff42, primitive: m25, model: affordances/aff42.yaml,
  pattern: 000+00+00-00000000}
- {id: aff34/m17, starts: 0, ends: 0, affordance: aff34, primitive: m17, model: affordances/aff34.yaml,
  pattern: '-00000000000000000'}
- {id: aff43/m09, starts: 0, ends: 0, affordance: aff43, primitive: m09, model: affordances/aff43.yaml,
  pattern: 000000-++000000000}
- {id: aff44/m05, starts: 0, ends: 0, affordance: aff44, primitive: m05, model: affordances/aff44.yaml,
  pattern: +--+00000000000000}
- {id: aff45/m10, starts: 0, ends: 0, affordance: aff45, primitive: m10, model: affordances/aff45.yaml,
  pattern: +00+0000++00000000}
- {id: aff46/m13, starts: 0, ends: 0, affordance: aff46, primitive: m13, model: affordances/aff46.yaml,
  pattern: +00+0000-+00000000}
- {id: aff11/m16, starts: 0, ends: 0, affordance: aff11, primitive: m16, model: affordances/aff11.yaml,
  pattern: -00-00000-00000000}
- {id: aff47/m27, starts: 0, ends: 0, affordance: aff47, primitive: m27, model: affordances/aff47.yaml,
  pattern: -000--000000000000}
- {id: aff48/m20, starts: 0, ends: 0, affordance: aff48, primitive: m20, model: affordances/aff48.yaml,
  pattern: -00-00+00000000000}
- {id: aff04/m03, starts: 0, ends: 0, affordance: aff04, primitive: m03, model: affordances/aff04.yaml,
  pattern: 000-00-00-00000000}
- {id: aff35/m12, starts: 0, ends: 0, affordance: aff35, primitive: m12, model: affordances/aff35.yaml,
  pattern: -00-00000000000000}
- {id: aff52/m25, starts: 0, ends: 0, affordance: aff52, primitive: m25, model: affordances/aff52.yaml,
  pattern: 00000-+00-00000000}
- {id: aff30/m26, starts: 0, ends: 0, affordance: aff30, primitive: m26, model: affordances/aff30.yaml,
  pattern: 000+00-00-00000000}
- {id: aff53/m17, starts: 0, ends: 0, affordance: aff53, primitive: m17, model: affordances/aff53.yaml,
  pattern: 000-00000000000000}
- {id: aff35/m16, starts: 0, ends: 0, affordance: aff35, primitive: m16, model: affordances/aff35.yaml,
  pattern: -00-00000000000000}
- {id: aff00/m20, starts: 0, ends: 0, affordance: aff00, primitive: m20, model: affordances/aff00.yaml,
  pattern: -00-00+00+00000000}
- {id: aff10/m06, starts: 0, ends: 0, affordance: aff10, primitive: m06, model: affordances/aff10.yaml,
  pattern: +00+00000-00000000}
- {id: aff40/m13, starts: 0, ends: 0, affordance: aff40, primitive: m13, model: affordances/aff40.yaml,
  pattern: +00+0000-000000000}
edges:
- {from: aff00/m00, to: aff01/m01, count: 10, weight: 0.2222222222222222}
- {from: aff00/m00, to: aff34/m01, count: 34, weight: 0.7555555555555555}
- {from: aff00/m00, to: aff04/m03, count: 1, weight: 0.022222222222222223}
- {from: aff01/m01, to: aff02/m02, count: 6, weight: 0.6}
- {from: aff01/m01, to: aff29/m02, count: 4, weight: 0.4}
- {from: aff02/m02, to: aff03/m03, count: 16, weight: 0.5925925925925926}
- {from: aff02/m02, to: aff26/m03, count: 11, weight: 0.4074074074074074}
- {from: aff03/m03, to: aff04/m04, count: 16, weight: 1.0}
- {from: aff04/m04, to: aff05/m05, count: 46, weight: 0.92}
- {from: aff04/m04, to: aff44/m05, count: 4, weight: 0.08}
- {from: aff05/m05, to: aff06/m06, count: 42, weight: 0.9130434782608695}
- {from: aff05/m05, to: aff10/m06, count: 4, weight: 0.08695652173913043}
- {from: aff06/m06, to: aff07/m07, count: 45, weight: 1.0}
- {from: aff07/m07, to: aff08/m08, count: 11, weight: 0.22}
- {from: aff07/m07, to: aff31/m08, count: 32, weight: 0.64}
- {from: aff07/m07, to: aff38/m08, count: 6, weight: 0.12}
- {from: aff07/m07, to: aff09/m09, count: 1, weight: 0.02}
- {from: aff08/m08, to: aff09/m09, count: 8, weight: 0.7272727272727273}
- {from: aff08/m08, to: aff27/m09, count: 3, weight: 0.2727272727272727}
- {from: aff09/m09, to: aff10/m10, count: 7, weight: 0.23333333333333334}
- {from: aff09/m09, to: aff06/m10, count: 12, weight: 0.4}
- {from: aff09/m09, to: aff11/m11, count: 2, weight: 0.06666666666666667}
- {from: aff09/m09, to: aff45/m10, count: 1, weight: 0.03333333333333333}
- {from: aff09/m09, to: aff39/m10, count: 5, weight: 0.16666666666666666}
- {from: aff09/m09, to: aff28/m10, count: 3, weight: 0.1}
- {from: aff10/m10, to: aff11/m11, count: 8, weight: 1.0}
- {from: aff11/m11, to: aff12/m12, count: 39, weight: 0.78}
- {from: aff11/m11, to: aff35/m12, count: 10, weight: 0.2}
- {from: aff11/m11, to: aff40/m13, count: 1, weight: 0.02}
- {from: aff12/m12, to: aff13/m13, count: 21, weight: 0.5384615384615384}
- {from: aff12/m12, to: aff46/m13, count: 15, weight: 0.38461538461538464}
- {from: aff12/m12, to: aff40/m13, count: 3, weight: 0.07692307692307693}
- {from: aff13/m13, to: aff14/m14, count: 20, weight: 0.8}
- {from: aff13/m13, to: aff40/m14, count: 3, weight: 0.12}
- {from: aff13/m13, to: aff15/m15, count: 2, weight: 0.08}
- {from: aff14/m14, to: aff15/m15, count: 41, weight: 1.0}
- {from: aff15/m15, to: aff16/m16, count: 30, weight: 0.6}
- {from: aff15/m15, to: aff11/m16, count: 15, weight: 0.3}
- {from: aff15/m15, to: aff35/m16, count: 5, weight: 0.1}
- {from: aff16/m16, to: aff12/m17, count: 21, weight: 0.7}
- {from: aff16/m16, to: aff35/m17, count: 6, weight: 0.2}
- {from: aff16/m16, to: aff34/m17, count: 3, weight: 0.1}
- {from: aff12/m17, to: aff17/m18, count: 32, weight: 0.9411764705882353}
- {from: aff12/m17, to: aff36/m19, count: 1, weight: 0.029411764705882353}
- {from: aff12/m17, to: aff41/m18, count: 1, weight: 0.029411764705882353}
- {from: aff17/m18, to: aff18/m19, count: 16, weight: 0.35555555555555557}
- {from: aff17/m18, to: aff36/m19, count: 29, weight: 0.6444444444444445}
- {from: aff18/m19, to: aff19/m20, count: 11, weight: 0.6875}
- {from: aff18/m19, to: aff00/m20, count: 5, weight: 0.3125}
- {from: aff19/m20, to: aff00/m21, count: 7, weight: 0.17073170731707318}
- {from: aff19/m20, to: aff16/m21, count: 32, weight: 0.7804878048780488}
- {from: aff19/m20, to: aff12/m22, count: 2, weight: 0.04878048780487805}
- {from: aff00/m21, to: aff12/m22, count: 10, weight: 1.0}
- {from: aff12/m22, to: aff20/m23, count: 39, weight: 0.7959183673469388}
- {from: aff12/m22, to: aff32/m23, count: 10, weight: 0.20408163265306123}
- {from: aff20/m23, to: aff21/m24, count: 39, weight: 0.975}
- {from: aff20/m23, to: aff12/m24, count: 1, weight: 0.025}
- {from: aff21/m24, to: aff22/m25, count: 25, weight: 0.6410256410256411}
- {from: aff21/m24, to: aff42/m25, count: 13, weight: 0.3333333333333333}
- {from: aff21/m24, to: aff52/m25, count: 1, weight: 0.02564102564102564}
- {from: aff22/m25, to: aff23/m26, count: 27, weight: 0.9}
- {from: aff22/m25, to: aff30/m26, count: 3, weight: 0.1}
- {from: aff23/m26, to: aff24/m27, count: 42, weight: 0.9333333333333333}
- {from: aff23/m26, to: aff47/m27, count: 3, weight: 0.06666666666666667}
- {from: aff24/m27, to: aff25/m28, count: 44, weight: 1.0}
- {from: aff26/m03, to: aff04/m04, count: 11, weight: 1.0}
- {from: aff27/m09, to: aff28/m10, count: 4, weight: 0.3076923076923077}
- {from: aff27/m09, to: aff39/m10, count: 7, weight: 0.5384615384615384}
- {from: aff27/m09, to: aff45/m10, count: 2, weight: 0.15384615384615385}
- {from: aff28/m10, to: aff11/m11, count: 7, weight: 1.0}
- {from: aff16/m21, to: aff12/m22, count: 37, weight: 0.9736842105263158}
- {from: aff16/m21, to: aff20/m23, count: 1, weight: 0.02631578947368421}
- {from: aff29/m02, to: aff30/m03, count: 5, weight: 0.22727272727272727}
- {from: aff29/m02, to: aff23/m03, count: 9, weight: 0.4090909090909091}
- {from: aff29/m02, to: aff04/m03, count: 8, weight: 0.36363636363636365}
- {from: aff30/m03, to: aff04/m04, count: 5, weight: 1.0}
- {from: aff31/m08, to: aff09/m09, count: 17, weight: 0.53125}
- {from: aff31/m08, to: aff27/m09, count: 9, weight: 0.28125}
- {from: aff31/m08, to: aff43/m09, count: 6, weight: 0.1875}
- {from: aff32/m23, to: aff12/m24, count: 10, weight: 1.0}
- {from: aff12/m24, to: aff22/m25, count: 5, weight: 0.45454545454545453}
- {from: aff12/m24, to: aff42/m25, count: 3, weight: 0.2727272727272727}
- {from: aff12/m24, to: aff52/m25, count: 2, weight: 0.18181818181818182}
- {from: aff12/m24, to: aff23/m26, count: 1, weight: 0.09090909090909091}
- {from: aff33/m00, to: aff34/m01, count: 4, weight: 1.0}
- {from: aff34/m01, to: aff29/m02, count: 18, weight: 0.46153846153846156}
- {from: aff34/m01, to: aff02/m02, count: 21, weight: 0.5384615384615384}
- {from: aff23/m03, to: aff04/m04, count: 9, weight: 1.0}
- {from: aff06/m10, to: aff11/m11, count: 15, weight: 1.0}
- {from: aff35/m17, to: aff17/m18, count: 8, weight: 0.8}
- {from: aff35/m17, to: aff41/m18, count: 1, weight: 0.1}
- {from: aff35/m17, to: aff36/m19, count: 1, weight: 0.1}
- {from: aff36/m19, to: aff19/m20, count: 30, weight: 0.8823529411764706}
- {from: aff36/m19, to: aff48/m20, count: 4, weight: 0.11764705882352941}
- {from: aff38/m08, to: aff27/m09, count: 1, weight: 0.16666666666666666}
- {from: aff38/m08, to: aff09/m09, count: 4, weight: 0.6666666666666666}
- {from: aff38/m08, to: aff43/m09, count: 1, weight: 0.16666666666666666}
- {from: aff39/m10, to: aff11/m11, count: 15, weight: 1.0}
- {from: aff40/m14, to: aff15/m15, count: 6, weight: 1.0}
- {from: aff41/m18, to: aff36/m19, count: 3, weight: 1.0}
- {from: aff42/m25, to: aff24/m27, count: 1, weight: 0.0625}
- {from: aff42/m25, to: aff23/m26, count: 15, weight: 0.9375}
- {from: aff34/m17, to: aff17/m18, count: 2, weight: 0.6666666666666666}
- {from: aff34/m17, to: aff41/m18, count: 1, weight: 0.3333333333333333}
- {from: aff43/m09, to: aff06/m10, count: 3, weight: 0.42857142857142855}
- {from: aff43/m09, to: aff39/m10, count: 3, weight: 0.42857142857142855}
- {from: aff43/m09, to: aff10/m10, count: 1, weight: 0.14285714285714285}
- {from: aff44/m05, to: aff06/m06, count: 3, weight: 0.75}
- {from: aff44/m05, to: aff07/m07, count: 1, weight: 0.25}
- {from: aff45/m10, to: aff11/m11, count: 3, weight: 1.0}
- {from: aff46/m13, to: aff14/m14, count: 16, weight: 0.8}
- {from: aff46/m13, to: aff40/m14, count: 3, weight: 0.15}
- {from: aff46/m13, to: aff15/m15, count: 1, weight: 0.05}
- {from: aff11/m16, to: aff12/m17, count: 12, weight: 0.8}
- {from: aff11/m16, to: aff53/m17, count: 2, weight: 0.13333333333333333}
- {from: aff11/m16, to: aff35/m17, count: 1, weight: 0.06666666666666667}
- {from: aff47/m27, to: aff25/m28, count: 6, weight: 1.0}
- {from: aff48/m20, to: aff16/m21, count: 3, weight: 0.75}
- {from: aff48/m20, to: aff00/m21, count: 1, weight: 0.25}
- {from: aff04/m03, to: aff04/m04, count: 9, weight: 1.0}
- {from: aff35/m12, to: aff13/m13, count: 4, weight: 0.4}
- {from: aff35/m12, to: aff46/m13, count: 5, weight: 0.5}
- {from: aff35/m12, to: aff40/m13, count: 1, weight: 0.1}
- {from: aff52/m25, to: aff30/m26, count: 1, weight: 0.3333333333333333}
- {from: aff52/m25, to: aff23/m26, count: 2, weight: 0.6666666666666666}
- {from: aff30/m26, to: aff47/m27, count: 3, weight: 0.75}
- {from: aff30/m26, to: aff24/m27, count: 1, weight: 0.25}
- {from: aff53/m17, to: aff17/m18, count: 3, weight: 1.0}
- {from: aff35/m16, to: aff12/m17, count: 1, weight: 0.2}
- {from: aff35/m16, to: aff35/m17, count: 3, weight: 0.6}
- {from: aff35/m16, to: aff53/m17, count: 1, weight: 0.2}
- {from: aff00/m20, to: aff00/m21, count: 2, weight: 0.4}
- {from: aff00/m20, to: aff16/m21, count: 3, weight: 0.6}
- {from: aff10/m06, to: aff07/m07, count: 4, weight: 1.0}
- {from: aff40/m13, to: aff14/m14, count: 5, weight: 1.0}
