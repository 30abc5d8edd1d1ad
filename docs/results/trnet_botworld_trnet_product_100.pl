% T-R net (product AND layer) learned by TD(0) Q-learning on Botworld, 100 teacher episodes, seed 0.
% Rule k: condition unit k's hyperplane w . x >= theta (theta calibrated to
% follow the net on the inputs its greedy policy visits); its action is the
% net's most frequent greedy action where rule k is the first true rule.
tr_program(trnet_product_100).
% goal region
tr_rule(trnet_product_100, 1,
    (x1),
    nil).
% condition 1 (threshold 0.090, net's 0.317); net's action at 3 of 12 inputs
tr_rule(trnet_product_100, 2,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0189*V1 + (-0.5623)*V2 + (-0.4053)*V3 + (-0.0579)*V4 + 0.2749*V5 + (-0.4045)*V6 + 0.1799*V7 + (-0.3559)*V8 + 0.4258*V9 >= 0.09 - 1e-09),
    durative(turn_cw)).
% condition 2 (threshold 0.002, net's 0.806); net's action at 3 of 12 inputs
tr_rule(trnet_product_100, 3,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0554)*V1 + 0.7913*V2 + (-0.9839)*V3 + 0.0428*V4 + (-0.2864)*V5 + 0.0094*V6 + (-0.5606)*V7 + 0.2484*V8 + 0.7914*V9 >= 0.0024 - 1e-09),
    durative(turn_ccw)).
% condition 3 (threshold -0.698, net's 0.604); net's action at 4 of 12 inputs
tr_rule(trnet_product_100, 4,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0127*V1 + (-1.4053)*V2 + 0.2704*V3 + 0.1995*V4 + 0.001*V5 + (-0.4603)*V6 + (-0.2813)*V7 + 0.1094*V8 + (-0.1339)*V9 >= (-0.6978) - 1e-09),
    durative(move)).
% condition 4 (threshold 0.188, net's 0.188); net's action at 0 of 12 inputs
tr_rule(trnet_product_100, 5,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.1638)*V1 + (-0.2075)*V2 + (-1.2738)*V3 + 0.1662*V4 + (-0.4286)*V5 + 0.1756*V6 + 0.2374*V7 + 0.0634*V8 + 0.2882*V9 >= 0.1883 - 1e-09),
    durative(turn_ccw)).
% condition 5 (threshold 0.375, net's 0.375); net's action at 0 of 12 inputs
tr_rule(trnet_product_100, 6,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.017)*V1 + (-0.1045)*V2 + (-0.5279)*V3 + 0.0628*V4 + 0.2837*V5 + 0.1336*V6 + (-0.1776)*V7 + (-0.0422)*V8 + (-0.0421)*V9 >= 0.3753 - 1e-09),
    durative(turn_ccw)).
% condition 6 (threshold -0.212, net's -0.212); net's action at 0 of 12 inputs
tr_rule(trnet_product_100, 7,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0969*V1 + (-0.8604)*V2 + (-0.1435)*V3 + (-0.1343)*V4 + 0.0453*V5 + (-0.0124)*V6 + 0.1068*V7 + (-0.3632)*V8 + 0.2182*V9 >= (-0.2123) - 1e-09),
    durative(move)).
% condition 7 (threshold 0.900, net's 0.900); net's action at 0 of 12 inputs
tr_rule(trnet_product_100, 8,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0088*V1 + 0.1737*V2 + (-0.0467)*V3 + (-0.0003)*V4 + 0.259*V5 + (-0.215)*V6 + (-0.3309)*V7 + (-0.0867)*V8 + (-0.0034)*V9 >= 0.9001 - 1e-09),
    ballistic(grab)).
% condition 8 (threshold 0.458, net's 0.458); net's action at 2 of 12 inputs
tr_rule(trnet_product_100, 9,
    (true),
    ballistic(grab)).
