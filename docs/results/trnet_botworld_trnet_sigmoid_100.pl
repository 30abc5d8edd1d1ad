% T-R net (sigmoid AND layer) learned by TD(0) Q-learning on Botworld, 100 teacher episodes, seed 0.
% Rule k: condition unit k's hyperplane w . x >= theta (theta calibrated to
% follow the net on the inputs its greedy policy visits); its action is the
% net's most frequent greedy action where rule k is the first true rule.
tr_program(trnet_sigmoid_100).
% goal region
tr_rule(trnet_sigmoid_100, 1,
    (x1),
    nil).
% condition 1 (threshold 0.585, net's 0.585); net's action at 2 of 12 inputs
tr_rule(trnet_sigmoid_100, 2,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0126*V1 + 1.4042*V2 + (-0.1264)*V3 + (-0.2229)*V4 + (-0.4432)*V5 + 0.0909*V6 + 0.3097*V7 + (-0.5192)*V8 + (-0.6948)*V9 >= 0.5848 - 1e-09),
    ballistic(grab)).
% condition 2 (threshold -0.555, net's 0.972); net's action at 4 of 12 inputs
tr_rule(trnet_sigmoid_100, 3,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.1265)*V1 + (-0.1325)*V2 + (-0.3476)*V3 + (-0.5336)*V4 + (-0.0418)*V5 + (-0.1719)*V6 + (-0.0933)*V7 + (-0.0887)*V8 + (-0.056)*V9 >= (-0.5546) - 1e-09),
    durative(move)).
% condition 3 (threshold 0.093, net's 0.093); net's action at 2 of 12 inputs
tr_rule(trnet_sigmoid_100, 4,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0412*V1 + (-0.2025)*V2 + 1.1479*V3 + (-0.5372)*V4 + (-0.3152)*V5 + (-0.057)*V6 + 0.044*V7 + (-0.6537)*V8 + (-0.5323)*V9 >= 0.0929 - 1e-09),
    durative(move)).
% condition 4 (threshold -0.622, net's 0.855); net's action at 2 of 12 inputs
tr_rule(trnet_sigmoid_100, 5,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0922)*V1 + (-0.2379)*V2 + (-0.0073)*V3 + (-0.4428)*V4 + (-0.101)*V5 + (-0.0199)*V6 + (-0.0024)*V7 + (-0.1884)*V8 + (-0.0681)*V9 >= (-0.6216) - 1e-09),
    durative(turn_cw)).
% condition 5 (threshold 0.980, net's 0.980); net's action at 0 of 12 inputs
tr_rule(trnet_sigmoid_100, 6,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0654)*V1 + (-0.249)*V2 + 0.0449*V3 + (-0.2914)*V4 + (-0.2087)*V5 + 0.1105*V6 + 0.0822*V7 + (-0.2498)*V8 + (-0.0545)*V9 >= 0.9795 - 1e-09),
    durative(turn_cw)).
% condition 6 (threshold 0.503, net's 0.503); net's action at 0 of 12 inputs
tr_rule(trnet_sigmoid_100, 7,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0314)*V1 + (-0.2881)*V2 + (-0.0056)*V3 + (-0.0869)*V4 + 0.0225*V6 + (-0.1901)*V7 + (-0.4115)*V8 + 0.4089*V9 >= 0.5029 - 1e-09),
    durative(turn_cw)).
% condition 7 (threshold 0.722, net's 0.722); net's action at 0 of 12 inputs
tr_rule(trnet_sigmoid_100, 8,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.1288)*V1 + (-0.2611)*V2 + (-0.0051)*V3 + (-0.4052)*V4 + (-0.2832)*V5 + (-0.0774)*V6 + (-0.1089)*V7 + (-0.4113)*V8 + 0.0403*V9 >= 0.722 - 1e-09),
    durative(turn_ccw)).
% condition 8 (threshold 0.300, net's 0.300); net's action at 2 of 12 inputs
tr_rule(trnet_sigmoid_100, 9,
    (true),
    durative(turn_ccw)).
