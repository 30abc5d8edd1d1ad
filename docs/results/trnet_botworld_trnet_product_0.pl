% T-R net (product AND layer) learned by TD(0) Q-learning on Botworld, 0 teacher episodes, seed 0.
% Rule k: condition unit k's hyperplane w . x >= theta (theta calibrated to
% follow the net on the inputs its greedy policy visits); its action is the
% net's most frequent greedy action where rule k is the first true rule.
tr_program(trnet_product_0).
% goal region
tr_rule(trnet_product_0, 1,
    (x1),
    nil).
% condition 1 (threshold -0.083, net's 0.266); net's action at 4 of 11 inputs
tr_rule(trnet_product_0, 2,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.2041*V1 + (-1.1771)*V2 + 0.683*V3 + (-0.4337)*V4 + (-0.0679)*V5 + (-0.1779)*V6 + (-0.2797)*V7 + 0.2685*V8 + 0.1931*V9 >= (-0.0826) - 1e-09),
    durative(move)).
% condition 2 (threshold -0.101, net's -0.249); net's action at 2 of 11 inputs
tr_rule(trnet_product_0, 3,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.3323*V1 + (-0.9756)*V2 + (-0.6534)*V3 + (-0.411)*V4 + 0.1018*V5 + (-0.062)*V6 + 0.0506*V7 + (-0.0226)*V8 + 0.1683*V9 >= (-0.1014) - 1e-09),
    durative(turn_ccw)).
% condition 3 (threshold -0.304, net's -0.304); net's action at 1 of 11 inputs
tr_rule(trnet_product_0, 4,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0958*V1 + (-0.3505)*V2 + (-0.4943)*V3 + (-0.0792)*V4 + (-0.0559)*V5 + (-0.623)*V6 + (-0.2884)*V7 + (-0.4103)*V8 + 0.6196*V9 >= (-0.3038) - 1e-09),
    durative(turn_cw)).
% condition 4 (threshold 0.383, net's 0.383); net's action at 0 of 11 inputs
tr_rule(trnet_product_0, 5,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.027)*V1 + (-0.3699)*V2 + (-0.1633)*V3 + (-0.3526)*V4 + 0.0032*V5 + 0.2*V6 + 0.0801*V7 + (-0.1232)*V8 + 0.1361*V9 >= 0.3828 - 1e-09),
    ballistic(grab)).
% condition 5 (threshold -0.020, net's -0.020); net's action at 1 of 11 inputs
tr_rule(trnet_product_0, 6,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.2828)*V1 + (-0.2365)*V2 + (-1.2403)*V3 + 0.0322*V4 + (-0.428)*V5 + 0.2576*V6 + 0.3151*V7 + 0.2848*V8 + (-0.1588)*V9 >= (-0.0201) - 1e-09),
    durative(turn_ccw)).
% condition 6 (threshold 0.686, net's 0.686); net's action at 0 of 11 inputs
tr_rule(trnet_product_0, 7,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0053)*V1 + (-0.2262)*V2 + (-0.1934)*V3 + (-0.1647)*V4 + 0.1652*V5 + (-0.1013)*V6 + (-0.1055)*V7 + (-0.0527)*V8 + 0.0759*V9 >= 0.6856 - 1e-09),
    ballistic(grab)).
% condition 7 (threshold 0.462, net's 0.462); net's action at 1 of 11 inputs
tr_rule(trnet_product_0, 8,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0215)*V1 + (-0.5096)*V2 + (-0.262)*V3 + (-0.1037)*V4 + 0.5531*V5 + (-0.1133)*V6 + (-0.2154)*V7 + 0.0631*V8 + (-0.1818)*V9 >= 0.4624 - 1e-09),
    durative(turn_ccw)).
% condition 8 (threshold 0.672, net's 0.672); net's action at 2 of 11 inputs
tr_rule(trnet_product_0, 9,
    (true),
    ballistic(grab)).
