format: skilligent.affordance/1
name: aff20
action: m25
actions: [m25, m32, m33]
action_prior: [0.6382978723404256, 0.19148936170212766, 0.1702127659574468]
cluster:
  pattern: 00000+000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 44
  primitives: {m25: 29, m32: 8, m33: 7}
  fixed:
    m25: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m32: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m33: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0016902735538046332}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001571591942086076}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0006798201127340255}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0016327628702873399}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_cup_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: kettle_hand_distance, kind: continuous, noise: 0.0001, effect: false}
structure:
- [a, Y_teabag_distance]
- [a, Y_teabag_contact]
- [a, Y_teabag_weight]
- [a, Y_cup_distance]
- [a, Y_cup_contact]
- [a, Y_cup_weight]
- [a, Y_kettle_distance]
- [a, Y_kettle_contact]
- [a, Y_kettle_weight]
- [a, Y_hand_distance]
- [a, Y_hand_contact]
- [a, Y_hand_weight]
- [a, Y_teabag_cup_distance]
- [a, Y_teabag_cup_horizontal_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_kettle_horizontal_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_kettle_horizontal_distance]
- [a, Y_cup_hand_distance]
- [a, Y_kettle_hand_distance]
- [Z_teabag_distance, S_teabag_distance]
- [S_teabag_distance, Y_teabag_distance]
- [Z_teabag_contact, S_teabag_contact]
- [S_teabag_contact, Y_teabag_contact]
- [Z_teabag_weight, S_teabag_weight]
- [S_teabag_weight, Y_teabag_weight]
- [Z_cup_distance, S_cup_distance]
- [S_cup_distance, Y_cup_distance]
- [Z_cup_contact, S_cup_contact]
- [S_cup_contact, Y_cup_contact]
- [Z_cup_weight, S_cup_weight]
- [S_cup_weight, Y_cup_weight]
- [Z_kettle_distance, S_kettle_distance]
- [S_kettle_distance, Y_kettle_distance]
- [Z_kettle_contact, S_kettle_contact]
- [S_kettle_contact, Y_kettle_contact]
- [Z_kettle_weight, S_kettle_weight]
- [S_kettle_weight, Y_kettle_weight]
- [Z_hand_distance, S_hand_distance]
- [S_hand_distance, Y_hand_distance]
- [Z_hand_contact, S_hand_contact]
- [S_hand_contact, Y_hand_contact]
- [Z_hand_weight, S_hand_weight]
- [S_hand_weight, Y_hand_weight]
- [Z_teabag_cup_distance, S_teabag_cup_distance]
- [S_teabag_cup_distance, Y_teabag_cup_distance]
- [Z_teabag_cup_horizontal_distance, S_teabag_cup_horizontal_distance]
- [S_teabag_cup_horizontal_distance, Y_teabag_cup_horizontal_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_kettle_horizontal_distance, S_teabag_kettle_horizontal_distance]
- [S_teabag_kettle_horizontal_distance, Y_teabag_kettle_horizontal_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_kettle_horizontal_distance, S_cup_kettle_horizontal_distance]
- [S_cup_kettle_horizontal_distance, Y_cup_kettle_horizontal_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.03770752848140884, std: 0.01164046706533641}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m25: {weight: 1.0, bias: -1.4981020794771315e-05, std: 0.0016902735538046332}
      m32: {weight: 1.0, bias: -2.3806167810802494e-05, std: 0.0016902735538046332}
      m33: {weight: 1.0, bias: -2.0706851389370013e-05, std: 0.0016902735538046332}
    postcondition:
      m25: [0.012148471439263432, 0.06384042738550302]
      m32: [-0.0010765695899357178, 0.07278239417742166]
      m33: [-0.027987054442597685, 0.10504393300478948]
  teabag_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
      m32:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0, m32: 0, m33: 0}
  teabag_weight:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
      m32:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0, m32: 0, m33: 0}
  cup_distance:
    pre: {mean: 0.0023327751132781595, std: 0.006022244305298513}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m25: {weight: 1.0, bias: 0.0002233362450898415, std: 0.001571591942086076}
      m32: {weight: 1.0, bias: 0.00016521126327550037, std: 0.001571591942086076}
      m33: {weight: 1.0, bias: 0.0010072384828391438, std: 0.001571591942086076}
    postcondition:
      m25: [-0.003646040390741348, 0.00686547619621774]
      m32: [-0.003354451285321031, 0.006539337682637303]
      m33: [-0.039920992159380435, 0.056512378104880336]
  cup_contact:
    pre: [0.021739130434782608, 0.9782608695652174]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003332222592469177, 0.9996667777407531]
      m32:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
      m33:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0012484394506866417, 0.9987515605493134]
    postcondition: {m25: 1, m32: 1, m33: 1}
  cup_weight:
    pre: [0.8775510204081632, 0.061224489795918366, 0.02040816326530612, 0.02040816326530612, 0.02040816326530612]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m25:
      - [0.034435261707988975, 0.00034435261707988976, 0.8956611570247932, 0.06921487603305784, 0.00034435261707988976]
      - [0.004901960784313726, 0.49019607843137264, 0.4950980392156864, 0.004901960784313726, 0.004901960784313726]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m32:
      - [0.12437810945273634, 0.0012437810945273634, 0.8718905472636816, 0.0012437810945273634, 0.0012437810945273634]
      - [0.004901960784313726, 0.49019607843137264, 0.4950980392156864, 0.004901960784313726, 0.004901960784313726]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m33:
      - [0.12437810945273634, 0.0012437810945273634, 0.623134328358209, 0.0012437810945273634, 0.25]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m25: 2, m32: 2, m33: 2}
  kettle_distance:
    pre: {mean: 0.22769787178788536, std: 0.0032684576525448487}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m25: {weight: 0.9822949442423582, bias: 0.0031432207627064526, std: 0.0006798201127340255}
      m32: {weight: 1.0, bias: -0.0005007658170144494, std: 0.0006798201127340255}
      m33: {weight: 0.9322662840306462, bias: 0.014570422719702991, std: 0.0006798201127340255}
    postcondition:
      m25: [0.2153882124851773, 0.23814661022922606]
      m32: [0.21987556786338935, 0.23416889447890088]
      m33: [0.21913336122125962, 0.2352626813737251]
  kettle_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
      m32:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0, m32: 0, m33: 0}
  kettle_weight:
    pre: [0.9375, 0.020833333333333332, 0.020833333333333332, 0.020833333333333332]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9990009990009988, 0.00033300033300033295, 0.00033300033300033295, 0.00033300033300033295]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m32:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m33:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0, m32: 0, m33: 0}
  hand_distance:
    pre: {mean: 0.25495876786440763, std: 0.0346262619687973}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m25: {weight: 1.0, bias: -0.0018793272257135317, std: 0.0016327628702873399}
      m32: {weight: 0.996889186608627, bias: -0.0002797131749944573, std: 0.0016327628702873399}
      m33: {weight: 0.9849657361696338, bias: 0.0016023345961235622, std: 0.0016327628702873399}
    postcondition:
      m25: [0.15842341771587165, 0.36148590059862074]
      m32: [0.1425945587760547, 0.3513450537057814]
      m33: [0.12293606319339573, 0.3420294493319571]
  hand_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
      m32:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0, m32: 0, m33: 0}
  hand_weight:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
      m32:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0, m32: 0, m33: 0}
  teabag_cup_distance:
    pre: {mean: 0.036026195636596134, std: 0.008647469731884204}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -5.363334708152421e-05, std: 0.0002636756356133917}
      m32: {weight: 1.0, bias: -3.3171150134622424e-05, std: 0.0001}
      m33: {weight: 1.0, bias: -0.00010536796287911926, std: 0.0004893892545235433}
    postcondition:
      m25: [0.013934248108912504, 0.060116269790105745]
      m32: [0.002083704112371604, 0.06843925111980262]
      m33: [-0.0007168426395578603, 0.06550826136503596]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0028907696794553627, std: 0.0030954614421993226}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 1.5078852935846865e-05, std: 0.0003009120057902402}
      m32: {weight: 1.0, bias: 3.7698518464407004e-06, std: 0.0001290710512300717}
      m33: {weight: 1.0, bias: -9.226590367150981e-05, std: 0.0001}
    postcondition:
      m25: [-0.001810866536299638, 0.006879657228532983]
      m32: [-0.0002688676775395066, 0.006223296910355124]
      m33: [-0.01774090661551027, 0.026226697515967554]
  teabag_kettle_distance:
    pre: {mean: 0.23916175961643676, std: 0.008120104229477378}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -0.0009114747649809275, std: 0.001154628683549051}
      m32: {weight: 1.0, bias: -0.0008390575256575737, std: 0.0008793442022639645}
      m33: {weight: 1.0, bias: 0.00032285975392540696, std: 0.001974747786190321}
    postcondition:
      m25: [0.21850502814785622, 0.2595001296417193]
      m32: [0.20815136590746708, 0.265327749110358]
      m33: [0.20852475622057265, 0.2678298052053826]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.21901484082024758, std: 0.0035865003570983234}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 0.00026533821068169626, std: 0.0010858678823896931}
      m32: {weight: 1.0, bias: -0.00025206696231208983, std: 0.0005588929234382497}
      m33: {weight: 1.0, bias: 0.0014564172455163568, std: 0.002066696933195565}
    postcondition:
      m25: [0.2071245593945902, 0.23097298406381425]
      m32: [0.2101115972614756, 0.2253680965141706]
      m33: [0.2084251804641836, 0.23677282924191026]
  teabag_hand_distance:
    pre: {mean: 0.2745823134648992, std: 0.035809638920963206}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -0.0020958897851396613, std: 0.001446863004621734}
      m32: {weight: 1.0, bias: -0.0011733438343958305, std: 0.0007241589962754447}
      m33: {weight: 1.0, bias: -0.0019742235793667857, std: 0.0009631417707882515}
    postcondition:
      m25: [0.17239913019019354, 0.3879383451880128]
      m32: [0.1382895079979606, 0.3881421953934763]
      m33: [0.17885955763545539, 0.32600171848055626]
  cup_kettle_distance:
    pre: {mean: 0.22831987251790312, std: 0.003564968682018448}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -0.0006275103147235036, std: 0.0009119877282070008}
      m32: {weight: 1.0, bias: -0.0007539810548410041, std: 0.0007618580713473663}
      m33: {weight: 1.0, bias: 0.0008239037962825031, std: 0.003048732057374933}
    postcondition:
      m25: [0.21539926163046477, 0.2393442213927264]
      m32: [0.21843611744903838, 0.23496363383746163]
      m33: [0.21382811987485278, 0.24909546892907058]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2188957206662524, std: 0.0038089422583414082}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 0.00024822770612145184, std: 0.0011032926224409066}
      m32: {weight: 1.0, bias: -0.00028225871853178666, std: 0.0005934207199223666}
      m33: {weight: 1.0, bias: 0.0018708717336944544, std: 0.0031647785560733844}
    postcondition:
      m25: [0.20608818879817545, 0.23148947328839106]
      m32: [0.20985921924424258, 0.22549064001916883]
      m33: [0.20360810281811595, 0.243012699430848]
  cup_hand_distance:
    pre: {mean: 0.2565360759497369, std: 0.033612617023718906}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -0.0018609204874425926, std: 0.001338909545132612}
      m32: {weight: 1.0, bias: -0.0011196286908954703, std: 0.0005702219522692648}
      m33: {weight: 1.0, bias: -0.002188492069643674, std: 0.001257626526888633}
    postcondition:
      m25: [0.15896731690554003, 0.36289388132820577]
      m32: [0.14292142611340458, 0.3523770663030537]
      m33: [0.1434083731401111, 0.33120957816925267]
  kettle_hand_distance:
    pre: {mean: 0.288311097070547, std: 0.04591501623472101}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 0.0, std: 0.0001}
      m32: {weight: 1.0, bias: 0.0, std: 0.0001}
      m33: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m25: [0.1589291927079568, 0.4154115535567289]
      m32: [0.15446924694900774, 0.4059414460011528]
      m33: [0.10073581217253824, 0.503865524531885]
