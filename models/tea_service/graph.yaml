format: skilligent.motivation-graph/1
nominal: [aff00/m00, aff42/m01, aff02/m02, aff03/m03, aff04/m04, aff05/m05, aff06/m06, aff19/m07, aff08/m08,
  aff38/m09, aff10/m10, aff57/m11, aff27/m12, aff28/m13, aff14/m14, aff15/m15, aff16/m16, aff16/m17, aff18/m18,
  aff05/m19, aff07/m20, aff12/m21, aff00/m22, aff05/m23, aff31/m24, aff32/m25, aff22/m26, aff23/m27, aff24/m28]
nodes:
- {id: aff00/m00, starts: 45, ends: 0, affordance: aff00, primitive: m00, model: affordances/aff00.yaml,
  pattern: -00-00+00+00000000}
- {id: aff01/m01, starts: 0, ends: 0, affordance: aff01, primitive: m01, model: affordances/aff01.yaml,
  pattern: -00000+00+00000000}
- {id: aff02/m02, starts: 0, ends: 0, affordance: aff02, primitive: m02, model: affordances/aff02.yaml,
  pattern: 0+0000000000000000}
- {id: aff03/m03, starts: 0, ends: 0, affordance: aff03, primitive: m03, model: affordances/aff03.yaml,
  pattern: 00++00-00-00000000}
- {id: aff04/m04, starts: 0, ends: 0, affordance: aff04, primitive: m04, model: affordances/aff04.yaml,
  pattern: 000-00-00-00000000}
- {id: aff05/m05, starts: 0, ends: 0, affordance: aff05, primitive: m05, model: affordances/aff05.yaml,
  pattern: '000000000000000000'}
- {id: aff06/m06, starts: 0, ends: 0, affordance: aff06, primitive: m06, model: affordances/aff06.yaml,
  pattern: +--000000000000000}
- {id: aff07/m07, starts: 0, ends: 0, affordance: aff07, primitive: m07, model: affordances/aff07.yaml,
  pattern: +00+00+00-00000000}
- {id: aff08/m08, starts: 0, ends: 0, affordance: aff08, primitive: m08, model: affordances/aff08.yaml,
  pattern: +00+00-00+00000000}
- {id: aff09/m09, starts: 0, ends: 0, affordance: aff09, primitive: m09, model: affordances/aff09.yaml,
  pattern: -00-00-00+00000000}
- {id: aff10/m10, starts: 0, ends: 0, affordance: aff10, primitive: m10, model: affordances/aff10.yaml,
  pattern: 000000-++000000000}
- {id: aff11/m11, starts: 0, ends: 0, affordance: aff11, primitive: m11, model: affordances/aff11.yaml,
  pattern: +00+00000-00000000}
- {id: aff12/m12, starts: 0, ends: 0, affordance: aff12, primitive: m12, model: affordances/aff12.yaml,
  pattern: -00-00+00-00000000}
- {id: aff13/m13, starts: 0, ends: 0, affordance: aff13, primitive: m13, model: affordances/aff13.yaml,
  pattern: +00+0000--00000000}
- {id: aff14/m14, starts: 0, ends: 0, affordance: aff14, primitive: m14, model: affordances/aff14.yaml,
  pattern: 00000000-000000000}
- {id: aff15/m15, starts: 0, ends: 0, affordance: aff15, primitive: m15, model: affordances/aff15.yaml,
  pattern: +00+00000+00000000}
- {id: aff16/m16, starts: 0, ends: 0, affordance: aff16, primitive: m16, model: affordances/aff16.yaml,
  pattern: -00-00000+00000000}
- {id: aff16/m17, starts: 0, ends: 0, affordance: aff16, primitive: m17, model: affordances/aff16.yaml,
  pattern: -00-00000+00000000}
- {id: aff17/m18, starts: 0, ends: 0, affordance: aff17, primitive: m18, model: affordances/aff17.yaml,
  pattern: 000000-00000000000}
- {id: aff18/m19, starts: 0, ends: 0, affordance: aff18, primitive: m19, model: affordances/aff18.yaml,
  pattern: 000000+--000000000}
- {id: aff19/m20, starts: 0, ends: 0, affordance: aff19, primitive: m20, model: affordances/aff19.yaml,
  pattern: +00+00+00000000000}
- {id: aff12/m21, starts: 0, ends: 0, affordance: aff12, primitive: m21, model: affordances/aff12.yaml,
  pattern: -00-00+00-00000000}
- {id: aff00/m22, starts: 0, ends: 0, affordance: aff00, primitive: m22, model: affordances/aff00.yaml,
  pattern: -00-00+00+00000000}
- {id: aff05/m23, starts: 0, ends: 0, affordance: aff05, primitive: m23, model: affordances/aff05.yaml,
  pattern: '000000000000000000'}
- {id: aff20/m24, starts: 0, ends: 0, affordance: aff20, primitive: m24, model: affordances/aff20.yaml,
  pattern: 0000+0000000000000}
- {id: aff21/m25, starts: 0, ends: 0, affordance: aff21, primitive: m25, model: affordances/aff21.yaml,
  pattern: 000+0++00-00000000}
- {id: aff22/m26, starts: 0, ends: 0, affordance: aff22, primitive: m26, model: affordances/aff22.yaml,
  pattern: 000000-00-00000000}
- {id: aff23/m27, starts: 0, ends: 0, affordance: aff23, primitive: m27, model: affordances/aff23.yaml,
  pattern: 0000--000000000000}
- {id: aff24/m28, starts: 0, ends: 49, affordance: aff24, primitive: m28, model: affordances/aff24.yaml,
  pattern: +00+00+00+00000000}
- {id: aff25/m10, starts: 0, ends: 0, affordance: aff25, primitive: m10, model: affordances/aff25.yaml,
  pattern: 000000-+0000000000}
- {id: aff27/m12, starts: 0, ends: 0, affordance: aff27, primitive: m12, model: affordances/aff27.yaml,
  pattern: -00-00000-00000000}
- {id: aff28/m13, starts: 0, ends: 0, affordance: aff28, primitive: m13, model: affordances/aff28.yaml,
  pattern: +00+00+0--00000000}
- {id: aff05/m18, starts: 0, ends: 0, affordance: aff05, primitive: m18, model: affordances/aff05.yaml,
  pattern: '000000000000000000'}
- {id: aff29/m19, starts: 0, ends: 0, affordance: aff29, primitive: m19, model: affordances/aff29.yaml,
  pattern: 000000+00000000000}
- {id: aff11/m20, starts: 0, ends: 0, affordance: aff11, primitive: m20, model: affordances/aff11.yaml,
  pattern: +00+00000-00000000}
- {id: aff30/m21, starts: 0, ends: 1, affordance: aff30, primitive: m21, model: affordances/aff30.yaml,
  pattern: -00-00+---00000000}
- {id: aff09/m22, starts: 0, ends: 0, affordance: aff09, primitive: m22, model: affordances/aff09.yaml,
  pattern: -00-00-00+00000000}
- {id: aff31/m24, starts: 0, ends: 0, affordance: aff31, primitive: m24, model: affordances/aff31.yaml,
  pattern: 0000++000000000000}
- {id: aff32/m25, starts: 0, ends: 0, affordance: aff32, primitive: m25, model: affordances/aff32.yaml,
  pattern: 000000+00-00000000}
- {id: aff33/m27, starts: 0, ends: 0, affordance: aff33, primitive: m27, model: affordances/aff33.yaml,
  pattern: 0000---00000000000}
- {id: aff18/m18, starts: 0, ends: 0, affordance: aff18, primitive: m18, model: affordances/aff18.yaml,
  pattern: 000000+--000000000}
- {id: aff07/m20, starts: 0, ends: 0, affordance: aff07, primitive: m20, model: affordances/aff07.yaml,
  pattern: +00+00+00-00000000}
- {id: aff35/m25, starts: 0, ends: 0, affordance: aff35, primitive: m25, model: affordances/aff35.yaml,
  pattern: 00000++00-00000000}
- {id: aff36/m02, starts: 0, ends: 0, affordance: aff36, primitive: m02, model: affordances/aff36.yaml,
  pattern: 0++000000000000000}
- {id: aff37/m03, starts: 0, ends: 0, affordance: aff37, primitive: m03, model: affordances/aff37.yaml,
  pattern: 000+00-00-00000000}
- {id: aff38/m09, starts: 0, ends: 0, affordance: aff38, primitive: m09, model: affordances/aff38.yaml,
  pattern: -00-00-00000000000}
- {id: aff39/m25, starts: 0, ends: 0, affordance: aff39, primitive: m25, model: affordances/aff39.yaml,
  pattern: 000+00+00-00000000}
- {id: aff40/m10, starts: 0, ends: 0, affordance: aff40, primitive: m10, model: affordances/aff40.yaml,
  pattern: 0000000++000000000}
- {id: aff05/m19, starts: 0, ends: 0, affordance: aff05, primitive: m19, model: affordances/aff05.yaml,
  pattern: '000000000000000000'}
- {id: aff41/m00, starts: 5, ends: 0, affordance: aff41, primitive: m00, model: affordances/aff41.yaml,
  pattern: -00+00+00+00000000}
- {id: aff42/m01, starts: 0, ends: 0, affordance: aff42, primitive: m01, model: affordances/aff42.yaml,
  pattern: -00000+00000000000}
- {id: aff22/m03, starts: 0, ends: 0, affordance: aff22, primitive: m03, model: affordances/aff22.yaml,
  pattern: 000000-00-00000000}
- {id: aff19/m07, starts: 0, ends: 0, affordance: aff19, primitive: m07, model: affordances/aff19.yaml,
  pattern: +00+00+00000000000}
- {id: aff19/m11, starts: 0, ends: 0, affordance: aff19, primitive: m11, model: affordances/aff19.yaml,
  pattern: +00+00+00000000000}
- {id: aff44/m12, starts: 0, ends: 0, affordance: aff44, primitive: m12, model: affordances/aff44.yaml,
  pattern: -00-00-00-00000000}
- {id: aff29/m18, starts: 0, ends: 0, affordance: aff29, primitive: m18, model: affordances/aff29.yaml,
  pattern: 000000+00000000000}
- {id: aff50/m05, starts: 0, ends: 0, affordance: aff50, primitive: m05, model: affordances/aff50.yaml,
  pattern: 000-00000000000000}
- {id: aff44/m09, starts: 0, ends: 0, affordance: aff44, primitive: m09, model: affordances/aff44.yaml,
  pattern: -00-00-00-00000000}
- {id: aff51/m10, starts: 0, ends: 0, affordance: aff51, primitive: m10, model: affordances/aff51.yaml,
  pattern: 0000000+0000000000}
- {id: aff52/m11, starts: 0, ends: 0, affordance: aff52, primitive: m11, model: affordances/aff52.yaml,
  pattern: +00+0000+000000000}
- {id: aff53/m14, starts: 0, ends: 0, affordance: aff53, primitive: m14, model: affordances/aff53.yaml,
  pattern: 000+0000-000000000}
- {id: aff19/m19, starts: 0, ends: 0, affordance: aff19, primitive: m19, model: affordances/aff19.yaml,
  pattern: +00+00+00000000000}
- {id: aff04/m26, starts: 0, ends: 0, affordance: aff04, primitive: m26, model: affordances/aff04.yaml,
  pattern: 000-00-00-00000000}
- {id: aff54/m03, starts: 0, ends: 0, affordance: aff54, primitive: m03, model: affordances/aff54.yaml,
  pattern: 00+000-00-00000000}
- {id: aff56/m14, starts: 0, ends: 0, affordance: aff56, primitive: m14, model: affordances/aff56.yaml,
  pattern: +00+0000-+00000000}
- {id: aff57/m07, starts: 0, ends: 0, affordance: aff57, primitive: m07, model: affordances/aff57.yaml,
  pattern: +00+00000000000000}
- {id: aff56/m13, starts: 0, ends: 0, affordance: aff56, primitive: m13, model: affordances/aff56.yaml,
  pattern: +00+0000-+00000000}
- {id: aff27/m16, starts: 0, ends: 0, affordance: aff27, primitive: m16, model: affordances/aff27.yaml,
  pattern: -00-00000-00000000}
- {id: aff58/m17, starts: 0, ends: 0, affordance: aff58, primitive: m17, model: affordances/aff58.yaml,
  pattern: -00-00000000000000}
- {id: aff60/m21, starts: 0, ends: 0, affordance: aff60, primitive: m21, model: affordances/aff60.yaml,
  pattern: -00-00+00000000000}
- {id: aff16/m22, starts: 0, ends: 0, affordance: aff16, primitive: m22, model: affordances/aff16.yaml,
  pattern: -00-00000+00000000}
- {id: aff63/m13, starts: 0, ends: 0, affordance: aff63, primitive: m13, model: affordances/aff63.yaml,
  pattern: +00+00+0-+00000000}
- {id: aff65/m06, starts: 0, ends: 0, affordance: aff65, primitive: m06, model: affordances/aff65.yaml,
  pattern: '+00000000000000000'}
- {id: aff57/m11, starts: 0, ends: 0, affordance: aff57, primitive: m11, model: affordances/aff57.yaml,
  pattern: +00+00000000000000}
- {id: aff06/m05, starts: 0, ends: 0, affordance: aff06, primitive: m05, model: affordances/aff06.yaml,
  pattern: +--000000000000000}
- {id: aff67/m01, starts: 0, ends: 0, affordance: aff67, primitive: m01, model: affordances/aff67.yaml,
  pattern: '-00000000000000000'}
- {id: aff69/m02, starts: 0, ends: 0, affordance: aff69, primitive: m02, model: affordances/aff69.yaml,
  pattern: -+0000+00000000000}
- {id: aff70/m07, starts: 0, ends: 0, affordance: aff70, primitive: m07, model: affordances/aff70.yaml,
  pattern: +00+00-00000000000}
- {id: aff75/m20, starts: 0, ends: 0, affordance: aff75, primitive: m20, model: affordances/aff75.yaml,
  pattern: 000+00+00000000000}
- {id: aff05/m01, starts: 0, ends: 0, affordance: aff05, primitive: m01, model: affordances/aff05.yaml,
  pattern: '000000000000000000'}
- {id: aff76/m02, starts: 0, ends: 0, affordance: aff76, primitive: m02, model: affordances/aff76.yaml,
  pattern: -++000+00000000000}
- {id: aff75/m19, starts: 0, ends: 0, affordance: aff75, primitive: m19, model: affordances/aff75.yaml,
  pattern: 000+00+00000000000}
- {id: aff37/m26, starts: 0, ends: 0, affordance: aff37, primitive: m26, model: affordances/aff37.yaml,
  pattern: 000+00-00-00000000}
- {id: aff58/m16, starts: 0, ends: 0, affordance: aff58, primitive: m16, model: affordances/aff58.yaml,
  pattern: -00-00000000000000}
- {id: aff07/m11, starts: 0, ends: 0, affordance: aff07, primitive: m11, model: affordances/aff07.yaml,
  pattern: +00+00+00-00000000}
- {id: aff00/m21, starts: 0, ends: 0, affordance: aff00, primitive: m21, model: affordances/aff00.yaml,
  pattern: -00-00+00+00000000}
- {id: aff11/m07, starts: 0, ends: 0, affordance: aff11, primitive: m07, model: affordances/aff11.yaml,
  pattern: +00+00000-00000000}
edges:
- {from: aff00/m00, to: aff01/m01, count: 14, weight: 0.3111111111111111}
- {from: aff00/m00, to: aff42/m01, count: 22, weight: 0.4888888888888889}
- {from: aff00/m00, to: aff67/m01, count: 4, weight: 0.08888888888888889}
- {from: aff00/m00, to: aff05/m01, count: 5, weight: 0.1111111111111111}
- {from: aff01/m01, to: aff02/m02, count: 10, weight: 0.7142857142857143}
- {from: aff01/m01, to: aff36/m02, count: 4, weight: 0.2857142857142857}
- {from: aff02/m02, to: aff03/m03, count: 18, weight: 0.6206896551724138}
- {from: aff02/m02, to: aff54/m03, count: 11, weight: 0.3793103448275862}
- {from: aff03/m03, to: aff04/m04, count: 23, weight: 1.0}
- {from: aff04/m04, to: aff05/m05, count: 34, weight: 0.68}
- {from: aff04/m04, to: aff06/m06, count: 2, weight: 0.04}
- {from: aff04/m04, to: aff50/m05, count: 6, weight: 0.12}
- {from: aff04/m04, to: aff65/m06, count: 1, weight: 0.02}
- {from: aff04/m04, to: aff06/m05, count: 6, weight: 0.12}
- {from: aff04/m04, to: aff19/m07, count: 1, weight: 0.02}
- {from: aff05/m05, to: aff06/m06, count: 34, weight: 1.0}
- {from: aff06/m06, to: aff07/m07, count: 10, weight: 0.23809523809523808}
- {from: aff06/m06, to: aff19/m07, count: 22, weight: 0.5238095238095238}
- {from: aff06/m06, to: aff57/m07, count: 3, weight: 0.07142857142857142}
- {from: aff06/m06, to: aff70/m07, count: 2, weight: 0.047619047619047616}
- {from: aff06/m06, to: aff11/m07, count: 4, weight: 0.09523809523809523}
- {from: aff06/m06, to: aff08/m08, count: 1, weight: 0.023809523809523808}
- {from: aff07/m07, to: aff08/m08, count: 10, weight: 1.0}
- {from: aff08/m08, to: aff09/m09, count: 18, weight: 0.36}
- {from: aff08/m08, to: aff38/m09, count: 23, weight: 0.46}
- {from: aff08/m08, to: aff44/m09, count: 9, weight: 0.18}
- {from: aff09/m09, to: aff10/m10, count: 13, weight: 0.7222222222222222}
- {from: aff09/m09, to: aff25/m10, count: 3, weight: 0.16666666666666666}
- {from: aff09/m09, to: aff40/m10, count: 2, weight: 0.1111111111111111}
- {from: aff10/m10, to: aff11/m11, count: 7, weight: 0.21875}
- {from: aff10/m10, to: aff19/m11, count: 6, weight: 0.1875}
- {from: aff10/m10, to: aff12/m12, count: 2, weight: 0.0625}
- {from: aff10/m10, to: aff57/m11, count: 10, weight: 0.3125}
- {from: aff10/m10, to: aff52/m11, count: 3, weight: 0.09375}
- {from: aff10/m10, to: aff44/m12, count: 1, weight: 0.03125}
- {from: aff10/m10, to: aff07/m11, count: 3, weight: 0.09375}
- {from: aff11/m11, to: aff12/m12, count: 2, weight: 0.25}
- {from: aff11/m11, to: aff27/m12, count: 6, weight: 0.75}
- {from: aff12/m12, to: aff13/m13, count: 6, weight: 0.4}
- {from: aff12/m12, to: aff56/m13, count: 6, weight: 0.4}
- {from: aff12/m12, to: aff28/m13, count: 1, weight: 0.06666666666666667}
- {from: aff12/m12, to: aff63/m13, count: 1, weight: 0.06666666666666667}
- {from: aff12/m12, to: aff14/m14, count: 1, weight: 0.06666666666666667}
- {from: aff13/m13, to: aff14/m14, count: 9, weight: 1.0}
- {from: aff14/m14, to: aff15/m15, count: 42, weight: 1.0}
- {from: aff15/m15, to: aff16/m16, count: 24, weight: 0.48}
- {from: aff15/m15, to: aff27/m16, count: 20, weight: 0.4}
- {from: aff15/m15, to: aff58/m16, count: 6, weight: 0.12}
- {from: aff16/m16, to: aff16/m17, count: 24, weight: 1.0}
- {from: aff16/m17, to: aff17/m18, count: 8, weight: 0.19047619047619047}
- {from: aff16/m17, to: aff05/m18, count: 6, weight: 0.14285714285714285}
- {from: aff16/m17, to: aff18/m18, count: 22, weight: 0.5238095238095238}
- {from: aff16/m17, to: aff29/m18, count: 4, weight: 0.09523809523809523}
- {from: aff16/m17, to: aff19/m20, count: 2, weight: 0.047619047619047616}
- {from: aff17/m18, to: aff18/m19, count: 5, weight: 0.5555555555555556}
- {from: aff17/m18, to: aff29/m19, count: 3, weight: 0.3333333333333333}
- {from: aff17/m18, to: aff19/m20, count: 1, weight: 0.1111111111111111}
- {from: aff18/m19, to: aff19/m20, count: 9, weight: 0.9}
- {from: aff18/m19, to: aff07/m20, count: 1, weight: 0.1}
- {from: aff19/m20, to: aff12/m21, count: 26, weight: 0.9285714285714286}
- {from: aff19/m20, to: aff60/m21, count: 2, weight: 0.07142857142857142}
- {from: aff12/m21, to: aff00/m22, count: 20, weight: 0.5263157894736842}
- {from: aff12/m21, to: aff09/m22, count: 11, weight: 0.2894736842105263}
- {from: aff12/m21, to: aff32/m25, count: 1, weight: 0.02631578947368421}
- {from: aff12/m21, to: aff16/m22, count: 3, weight: 0.07894736842105263}
- {from: aff12/m21, to: aff05/m23, count: 3, weight: 0.07894736842105263}
- {from: aff00/m22, to: aff05/m23, count: 27, weight: 1.0}
- {from: aff05/m23, to: aff20/m24, count: 17, weight: 0.3617021276595745}
- {from: aff05/m23, to: aff31/m24, count: 27, weight: 0.574468085106383}
- {from: aff05/m23, to: aff35/m25, count: 2, weight: 0.0425531914893617}
- {from: aff05/m23, to: aff32/m25, count: 1, weight: 0.02127659574468085}
- {from: aff20/m24, to: aff21/m25, count: 7, weight: 0.4117647058823529}
- {from: aff20/m24, to: aff35/m25, count: 10, weight: 0.5882352941176471}
- {from: aff21/m25, to: aff22/m26, count: 6, weight: 0.8571428571428571}
- {from: aff21/m25, to: aff04/m26, count: 1, weight: 0.14285714285714285}
- {from: aff22/m26, to: aff23/m27, count: 29, weight: 0.7631578947368421}
- {from: aff22/m26, to: aff33/m27, count: 7, weight: 0.18421052631578946}
- {from: aff22/m26, to: aff24/m28, count: 2, weight: 0.05263157894736842}
- {from: aff23/m27, to: aff24/m28, count: 37, weight: 1.0}
- {from: aff25/m10, to: aff27/m12, count: 3, weight: 0.3333333333333333}
- {from: aff25/m10, to: aff12/m12, count: 2, weight: 0.2222222222222222}
- {from: aff25/m10, to: aff52/m11, count: 4, weight: 0.4444444444444444}
- {from: aff27/m12, to: aff28/m13, count: 15, weight: 0.5}
- {from: aff27/m12, to: aff56/m13, count: 3, weight: 0.1}
- {from: aff27/m12, to: aff63/m13, count: 7, weight: 0.23333333333333334}
- {from: aff27/m12, to: aff13/m13, count: 3, weight: 0.1}
- {from: aff27/m12, to: aff14/m14, count: 2, weight: 0.06666666666666667}
- {from: aff28/m13, to: aff14/m14, count: 14, weight: 0.7777777777777778}
- {from: aff28/m13, to: aff53/m14, count: 1, weight: 0.05555555555555555}
- {from: aff28/m13, to: aff56/m14, count: 2, weight: 0.1111111111111111}
- {from: aff28/m13, to: aff15/m15, count: 1, weight: 0.05555555555555555}
- {from: aff05/m18, to: aff29/m19, count: 2, weight: 0.25}
- {from: aff05/m18, to: aff18/m19, count: 4, weight: 0.5}
- {from: aff05/m18, to: aff30/m21, count: 1, weight: 0.125}
- {from: aff05/m18, to: aff75/m19, count: 1, weight: 0.125}
- {from: aff29/m19, to: aff11/m20, count: 3, weight: 0.1875}
- {from: aff29/m19, to: aff07/m20, count: 3, weight: 0.1875}
- {from: aff29/m19, to: aff19/m20, count: 7, weight: 0.4375}
- {from: aff29/m19, to: aff30/m21, count: 1, weight: 0.0625}
- {from: aff29/m19, to: aff12/m21, count: 2, weight: 0.125}
- {from: aff11/m20, to: aff30/m21, count: 1, weight: 0.3333333333333333}
- {from: aff11/m20, to: aff00/m22, count: 1, weight: 0.3333333333333333}
- {from: aff11/m20, to: aff32/m25, count: 1, weight: 0.3333333333333333}
- {from: aff30/m21, to: aff09/m22, count: 1, weight: 0.3333333333333333}
- {from: aff30/m21, to: aff00/m22, count: 2, weight: 0.6666666666666666}
- {from: aff09/m22, to: aff05/m23, count: 13, weight: 1.0}
- {from: aff31/m24, to: aff32/m25, count: 14, weight: 0.5185185185185185}
- {from: aff31/m24, to: aff39/m25, count: 11, weight: 0.4074074074074074}
- {from: aff31/m24, to: aff04/m26, count: 1, weight: 0.037037037037037035}
- {from: aff31/m24, to: aff22/m26, count: 1, weight: 0.037037037037037035}
- {from: aff32/m25, to: aff22/m26, count: 11, weight: 0.6470588235294118}
- {from: aff32/m25, to: aff37/m26, count: 5, weight: 0.29411764705882354}
- {from: aff32/m25, to: aff24/m28, count: 1, weight: 0.058823529411764705}
- {from: aff33/m27, to: aff24/m28, count: 8, weight: 1.0}
- {from: aff18/m18, to: aff29/m19, count: 10, weight: 0.37037037037037035}
- {from: aff18/m18, to: aff05/m19, count: 11, weight: 0.4074074074074074}
- {from: aff18/m18, to: aff19/m19, count: 4, weight: 0.14814814814814814}
- {from: aff18/m18, to: aff75/m19, count: 2, weight: 0.07407407407407407}
- {from: aff07/m20, to: aff12/m21, count: 7, weight: 0.7}
- {from: aff07/m20, to: aff00/m21, count: 3, weight: 0.3}
- {from: aff35/m25, to: aff22/m26, count: 12, weight: 1.0}
- {from: aff36/m02, to: aff37/m03, count: 5, weight: 0.4166666666666667}
- {from: aff36/m02, to: aff22/m03, count: 7, weight: 0.5833333333333334}
- {from: aff37/m03, to: aff04/m04, count: 6, weight: 1.0}
- {from: aff38/m09, to: aff10/m10, count: 15, weight: 0.6521739130434783}
- {from: aff38/m09, to: aff51/m10, count: 2, weight: 0.08695652173913043}
- {from: aff38/m09, to: aff40/m10, count: 1, weight: 0.043478260869565216}
- {from: aff38/m09, to: aff25/m10, count: 5, weight: 0.21739130434782608}
- {from: aff39/m25, to: aff22/m26, count: 8, weight: 0.7272727272727273}
- {from: aff39/m25, to: aff04/m26, count: 3, weight: 0.2727272727272727}
- {from: aff40/m10, to: aff11/m11, count: 1, weight: 0.25}
- {from: aff40/m10, to: aff12/m12, count: 1, weight: 0.25}
- {from: aff40/m10, to: aff57/m11, count: 1, weight: 0.25}
- {from: aff40/m10, to: aff07/m11, count: 1, weight: 0.25}
- {from: aff05/m19, to: aff07/m20, count: 6, weight: 0.5454545454545454}
- {from: aff05/m19, to: aff19/m20, count: 4, weight: 0.36363636363636365}
- {from: aff05/m19, to: aff75/m20, count: 1, weight: 0.09090909090909091}
- {from: aff41/m00, to: aff42/m01, count: 5, weight: 1.0}
- {from: aff42/m01, to: aff36/m02, count: 8, weight: 0.2962962962962963}
- {from: aff42/m01, to: aff02/m02, count: 18, weight: 0.6666666666666666}
- {from: aff42/m01, to: aff69/m02, count: 1, weight: 0.037037037037037035}
- {from: aff22/m03, to: aff04/m04, count: 9, weight: 1.0}
- {from: aff19/m07, to: aff08/m08, count: 26, weight: 1.0}
- {from: aff19/m11, to: aff44/m12, count: 2, weight: 0.2857142857142857}
- {from: aff19/m11, to: aff27/m12, count: 5, weight: 0.7142857142857143}
- {from: aff44/m12, to: aff28/m13, count: 2, weight: 0.4}
- {from: aff44/m12, to: aff63/m13, count: 3, weight: 0.6}
- {from: aff29/m18, to: aff12/m21, count: 1, weight: 0.25}
- {from: aff29/m18, to: aff75/m20, count: 1, weight: 0.25}
- {from: aff29/m18, to: aff18/m19, count: 1, weight: 0.25}
- {from: aff29/m18, to: aff29/m19, count: 1, weight: 0.25}
- {from: aff50/m05, to: aff06/m06, count: 6, weight: 1.0}
- {from: aff44/m09, to: aff51/m10, count: 1, weight: 0.1111111111111111}
- {from: aff44/m09, to: aff19/m11, count: 1, weight: 0.1111111111111111}
- {from: aff44/m09, to: aff10/m10, count: 4, weight: 0.4444444444444444}
- {from: aff44/m09, to: aff40/m10, count: 1, weight: 0.1111111111111111}
- {from: aff44/m09, to: aff25/m10, count: 1, weight: 0.1111111111111111}
- {from: aff44/m09, to: aff57/m11, count: 1, weight: 0.1111111111111111}
- {from: aff51/m10, to: aff52/m11, count: 3, weight: 1.0}
- {from: aff52/m11, to: aff27/m12, count: 6, weight: 0.6}
- {from: aff52/m11, to: aff12/m12, count: 4, weight: 0.4}
- {from: aff53/m14, to: aff15/m15, count: 4, weight: 1.0}
- {from: aff19/m19, to: aff19/m20, count: 4, weight: 1.0}
- {from: aff04/m26, to: aff23/m27, count: 4, weight: 0.8}
- {from: aff04/m26, to: aff24/m28, count: 1, weight: 0.2}
- {from: aff54/m03, to: aff04/m04, count: 12, weight: 1.0}
- {from: aff56/m14, to: aff15/m15, count: 3, weight: 1.0}
- {from: aff57/m07, to: aff08/m08, count: 5, weight: 1.0}
- {from: aff56/m13, to: aff14/m14, count: 8, weight: 0.8888888888888888}
- {from: aff56/m13, to: aff56/m14, count: 1, weight: 0.1111111111111111}
- {from: aff27/m16, to: aff58/m17, count: 8, weight: 0.4}
- {from: aff27/m16, to: aff16/m17, count: 12, weight: 0.6}
- {from: aff58/m17, to: aff18/m18, count: 5, weight: 0.625}
- {from: aff58/m17, to: aff17/m18, count: 1, weight: 0.125}
- {from: aff58/m17, to: aff05/m18, count: 2, weight: 0.25}
- {from: aff60/m21, to: aff16/m22, count: 1, weight: 0.3333333333333333}
- {from: aff60/m21, to: aff00/m22, count: 2, weight: 0.6666666666666666}
- {from: aff16/m22, to: aff05/m23, count: 4, weight: 1.0}
- {from: aff63/m13, to: aff53/m14, count: 3, weight: 0.2727272727272727}
- {from: aff63/m13, to: aff14/m14, count: 8, weight: 0.7272727272727273}
- {from: aff65/m06, to: aff19/m07, count: 3, weight: 0.42857142857142855}
- {from: aff65/m06, to: aff57/m07, count: 2, weight: 0.2857142857142857}
- {from: aff65/m06, to: aff70/m07, count: 2, weight: 0.2857142857142857}
- {from: aff57/m11, to: aff27/m12, count: 8, weight: 0.6666666666666666}
- {from: aff57/m11, to: aff12/m12, count: 4, weight: 0.3333333333333333}
- {from: aff06/m05, to: aff65/m06, count: 6, weight: 1.0}
- {from: aff67/m01, to: aff03/m03, count: 1, weight: 0.25}
- {from: aff67/m01, to: aff69/m02, count: 1, weight: 0.25}
- {from: aff67/m01, to: aff54/m03, count: 1, weight: 0.25}
- {from: aff67/m01, to: aff02/m02, count: 1, weight: 0.25}
- {from: aff69/m02, to: aff03/m03, count: 4, weight: 1.0}
- {from: aff70/m07, to: aff08/m08, count: 4, weight: 1.0}
- {from: aff75/m20, to: aff60/m21, count: 1, weight: 0.3333333333333333}
- {from: aff75/m20, to: aff12/m21, count: 2, weight: 0.6666666666666666}
- {from: aff05/m01, to: aff69/m02, count: 2, weight: 0.4}
- {from: aff05/m01, to: aff76/m02, count: 3, weight: 0.6}
- {from: aff76/m02, to: aff37/m03, count: 1, weight: 0.3333333333333333}
- {from: aff76/m02, to: aff22/m03, count: 2, weight: 0.6666666666666666}
- {from: aff75/m19, to: aff75/m20, count: 1, weight: 0.3333333333333333}
- {from: aff75/m19, to: aff19/m20, count: 1, weight: 0.3333333333333333}
- {from: aff75/m19, to: aff30/m21, count: 1, weight: 0.3333333333333333}
- {from: aff37/m26, to: aff23/m27, count: 4, weight: 0.8}
- {from: aff37/m26, to: aff33/m27, count: 1, weight: 0.2}
- {from: aff58/m16, to: aff16/m17, count: 6, weight: 1.0}
- {from: aff07/m11, to: aff27/m12, count: 2, weight: 0.5}
- {from: aff07/m11, to: aff44/m12, count: 2, weight: 0.5}
- {from: aff00/m21, to: aff00/m22, count: 2, weight: 0.6666666666666666}
- {from: aff00/m21, to: aff09/m22, count: 1, weight: 0.3333333333333333}
- {from: aff11/m07, to: aff08/m08, count: 4, weight: 1.0}
