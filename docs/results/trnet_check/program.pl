% T-R net (sigmoid AND layer) learned by TD(0) Q-learning on Botworld, 0 teacher episodes, seed 0.
% Rule k: condition unit k's hyperplane w . x >= theta (theta calibrated to
% follow the net on the inputs its greedy policy visits); its action is the
% net's most frequent greedy action where rule k is the first true rule.
tr_program(trnet_sigmoid_0).
% goal region
tr_rule(trnet_sigmoid_0, 1,
    (x1),
    nil).
% condition 1 (threshold 0.732, net's 0.732); net's action at 1 of 11 inputs
tr_rule(trnet_sigmoid_0, 2,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0346*V1 + (-0.5252)*V2 + (-0.3006)*V3 + 0.3333*V4 + 0.2004*V5 + (-0.0625)*V6 + (-0.0535)*V7 + 0.0936*V8 + 0.3257*V9 >= 0.7316 - 1e-09),
    durative(turn_cw)).
% condition 2 (threshold -0.028, net's -0.028); net's action at 4 of 11 inputs
tr_rule(trnet_sigmoid_0, 3,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0294*V1 + (-1.0392)*V2 + 1.1758*V3 + (-0.7305)*V4 + (-0.0995)*V5 + (-0.4668)*V6 + (-0.4392)*V7 + 0.0867*V8 + (-0.0544)*V9 >= (-0.0282) - 1e-09),
    durative(move)).
% condition 3 (threshold 0.819, net's 0.819); net's action at 0 of 11 inputs
tr_rule(trnet_sigmoid_0, 4,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0782)*V1 + (-0.5945)*V2 + (-0.2174)*V3 + 0.0169*V4 + (-0.1218)*V5 + 0.0131*V6 + (-0.288)*V7 + (-0.0159)*V8 + (-0.1605)*V9 >= 0.8187 - 1e-09),
    durative(move)).
% condition 4 (threshold 0.119, net's 0.119); net's action at 4 of 11 inputs
tr_rule(trnet_sigmoid_0, 5,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0422)*V1 + (-0.6979)*V2 + (-0.6216)*V3 + 0.7819*V4 + 0.1593*V5 + 0.287*V6 + 0.2291*V7 + 0.9489*V8 + 0.091*V9 >= 0.1188 - 1e-09),
    durative(turn_ccw)).
% condition 5 (threshold 0.654, net's 0.654); net's action at 0 of 11 inputs
tr_rule(trnet_sigmoid_0, 6,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), (-0.0514)*V1 + (-0.4205)*V2 + (-0.0099)*V3 + 0.2985*V4 + (-0.0251)*V5 + (-0.1506)*V6 + (-0.0378)*V7 + (-0.0648)*V8 + 0.036*V9 >= 0.6537 - 1e-09),
    ballistic(grab)).
% condition 6 (threshold 0.772, net's 0.772); net's action at 0 of 11 inputs
tr_rule(trnet_sigmoid_0, 7,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0095*V1 + (-0.1631)*V2 + (-0.075)*V3 + 0.383*V4 + 0.15*V5 + (-0.1889)*V6 + (-0.0959)*V7 + 0.0855*V8 + (-0.0535)*V9 >= 0.7718 - 1e-09),
    ballistic(grab)).
% condition 7 (threshold 0.725, net's 0.725); net's action at 0 of 11 inputs
tr_rule(trnet_sigmoid_0, 8,
    ((x1 -> V1 = 1 ; V1 = 0), (x2 -> V2 = 1 ; V2 = 0), (x3 -> V3 = 1 ; V3 = 0), (x4 -> V4 = 1 ; V4 = 0), (x5 -> V5 = 1 ; V5 = 0), (x6 -> V6 = 1 ; V6 = 0), (x7 -> V7 = 1 ; V7 = 0), (x8 -> V8 = 1 ; V8 = 0), (x9 -> V9 = 1 ; V9 = 0), 0.0879*V1 + (-0.4602)*V2 + (-0.0758)*V3 + 0.1217*V4 + (-0.0423)*V5 + (-0.0929)*V6 + (-0.0247)*V7 + 0.0706*V8 + (-0.0622)*V9 >= 0.7245 - 1e-09),
    durative(turn_ccw)).
% condition 8 (threshold 0.545, net's 0.545); net's action at 2 of 11 inputs
tr_rule(trnet_sigmoid_0, 9,
    (true),
    ballistic(grab)).
