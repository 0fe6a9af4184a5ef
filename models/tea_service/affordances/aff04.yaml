format: skilligent.affordance/1
name: aff04
action: m04
actions: [m04, m26]
action_prior: [0.8947368421052632, 0.10526315789473684]
cluster:
  pattern: 000-00-00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 55
  primitives: {m04: 50, m26: 5}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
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
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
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
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.012670246912495907, std: 0.008059516110983761}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m04: {weight: 1.0, bias: 0.003273360452610755, std: 0.002472717351181521}
      m26: {weight: 1.0, bias: -0.0027604032792257296, std: 0.002472717351181521}
    postcondition:
      m04: [0.00590189608236953, 0.021739335907885897]
      m26: [-0.016550095010730192, 0.07882960967684947]
  teabag_contact:
    pre: [0.10526315789473684, 0.8947368421052632]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 1, m26: 0}
  teabag_weight:
    pre: [0.10526315789473684, 0.8947368421052632]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 1, m26: 0}
  cup_distance:
    pre: {mean: 0.262572363032633, std: 0.09474960151254004}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m04: {weight: 0.0, bias: 0.08933392689125828, std: 0.0064890135808115075}
      m26: {weight: 1.0, bias: -0.00905423964435309, std: 0.0015947032180664686}
    postcondition:
      m04: [0.0688349672021821, 0.10983288658033447]
      m26: [-0.002537000932861235, 0.010340359697781035]
  cup_contact:
    pre: [0.8947368421052632, 0.10526315789473684]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m04: 0, m26: 1}
  cup_weight:
    pre: [0.85, 0.016666666666666666, 0.1, 0.016666666666666666, 0.016666666666666666]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m04:
      - [0.999216300940439, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.001655629139072848, 0.001655629139072848, 0.9933774834437088, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m04: 0, m26: 2}
  kettle_distance:
    pre: {mean: 0.48782544529169286, std: 0.08010826141168388}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m04: {weight: 0.4533249389169954, bias: 0.02574190689869319, std: 0.03493074678587477}
      m26: {weight: 1.0, bias: -0.03104144633533379, std: 0.005042206749709138}
    postcondition:
      m04: [0.12417813412168263, 0.38551395358759943]
      m26: [0.11362790027341915, 0.4487263838756843]
  kettle_contact:
    pre: [0.9824561403508771, 0.017543859649122806]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m26: 0}
  kettle_weight:
    pre: [0.9491525423728814, 0.01694915254237288, 0.01694915254237288, 0.01694915254237288]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m04:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m26:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m04: 0, m26: 0}
  hand_distance:
    pre: {mean: 0.3699527403232042, std: 0.08998065478290354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m04: {weight: 0.0, bias: 0.2167802647985223, std: 0.03405487557979116}
      m26: {weight: 1.0, bias: -0.05861769380507258, std: 0.0018375466267085713}
    postcondition:
      m04: [0.11486692766180448, 0.3186936019352401]
      m26: [0.06241657148830001, 0.0737349103077049]
  hand_contact:
    pre: [0.9824561403508771, 0.017543859649122806]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m26: 0}
  hand_weight:
    pre: [0.9824561403508771, 0.017543859649122806]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.26561153566057416, std: 0.09060245127401025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.0, bias: 0.08284195378994318, std: 0.006671815617154642}
      m26: {weight: 0.9968574989149093, bias: 0.0002590999076871065, std: 0.00032608656540267407}
    postcondition:
      m04: [0.06292914521030218, 0.10275476236958417]
      m26: [-0.014282589806130359, 0.07496945144845539]
  teabag_kettle_distance:
    pre: {mean: 0.4902823209525156, std: 0.08222971356165479}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.47325052265878587, bias: 0.0024307635715897407, std: 0.03477136341577362}
      m26: {weight: 1.0, bias: -0.026488220827128373, std: 0.00860201379304413}
    postcondition:
      m04: [0.11190966354793896, 0.37480240337598747]
      m26: [0.11967341799863088, 0.431838906023308]
  teabag_hand_distance:
    pre: {mean: 0.3724392272474651, std: 0.0967360179458431}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.0, bias: 0.21826750080739693, std: 0.033600676618056144}
      m26: {weight: 1.0, bias: -0.059114700240057515, std: 0.0007495509057600136}
    postcondition:
      m04: [0.11800401272197618, 0.31853098889281767]
      m26: [-0.04227620997388751, 0.13824685113389723]
  cup_kettle_distance:
    pre: {mean: 0.26653071322100635, std: 0.045701678451293255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.999999481870755, bias: 1.6894198542782846e-07, std: 0.0001}
      m26: {weight: 1.0, bias: -0.029800196696724818, std: 0.004712279034139695}
    postcondition:
      m04: [0.13495793672839937, 0.3894806924177018]
      m26: [0.10614167203280986, 0.4535479955450097]
  cup_hand_distance:
    pre: {mean: 0.24328585764311764, std: 0.04901014050766024}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.9999999679146565, bias: 1.6725202190981393e-08, std: 0.0001}
      m26: {weight: 1.0, bias: -0.05912485590354701, std: 0.0003604879264998473}
    postcondition:
      m04: [0.15592818290516164, 0.35410347556996413]
      m26: [0.06551181836786742, 0.06821092408101011]
  kettle_hand_distance:
    pre: {mean: 0.34768158986564757, std: 0.04629601186988679}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.9999997016353803, bias: 9.530633617638173e-08, std: 0.0001}
      m26: {weight: 0.9999997354070953, bias: 8.04830505296561e-08, std: 0.0001}
    postcondition:
      m04: [0.2526151048983128, 0.460239224602574]
      m26: [0.08140434891628928, 0.43904713559897574]
