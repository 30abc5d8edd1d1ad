% T-R net on the corner world (0 teacher episodes, seed 0); inputs are ranges / range_max.
tr_program(corner_trnet_sigmoid_0).
% condition 1: V = forward 0.245, turn_right 0.221, turn_left 0.256, stop 0.272
tr_rule(corner_trnet_sigmoid_0, 1,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.108)*V1 + (-0.156)*V2 + (-0.369)*V3 + (-0.042)*V4 + 0.077*V5 + 0.399*V6 + 0.259*V7 + 0.232*V8 + 0.133*V9 + 0.016*V10 + (-0.21)*V11 + (-0.415)*V12 + (-0.367)*V13 + (-0.097)*V14 + (-0.139)*V15 + (-0.067)*V16 >= 0.37 - 1e-09),
    durative(stop)).
% condition 2: V = forward 0.149, turn_right 0.099, turn_left 0.109, stop 0.111
tr_rule(corner_trnet_sigmoid_0, 2,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), 0.185*V1 + 0.197*V2 + (-0.046)*V3 + 0.089*V4 + (-0.028)*V5 + (-0.084)*V6 + (-0.032)*V7 + (-0.07)*V8 + (-0.26)*V9 + (-0.249)*V10 + (-0.074)*V11 + (-0.153)*V12 + 0.088*V13 + 0.03*V14 + 0.061*V15 + 0.034*V16 >= 0.61 - 1e-09),
    durative(forward)).
% condition 3: V = forward 0.014, turn_right -0.001, turn_left 0.010, stop 0.020
tr_rule(corner_trnet_sigmoid_0, 3,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), 0.07*V1 + (-0.043)*V2 + 0.048*V3 + (-0.105)*V4 + (-0.028)*V5 + (-0.102)*V6 + (-0.005)*V7 + (-0.124)*V8 + (-0.221)*V9 + 0.07*V10 + (-0.17)*V11 + (-0.131)*V12 + (-0.058)*V13 + 0.1*V14 + (-0.043)*V15 + 0.026*V16 >= 0.624 - 1e-09),
    durative(stop)).
% condition 4: V = forward 0.003, turn_right -0.001, turn_left 0.006, stop -0.004
tr_rule(corner_trnet_sigmoid_0, 4,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.014)*V1 + (-0.175)*V2 + 0.029*V3 + 0.058*V4 + (-0.037)*V5 + (-0.035)*V6 + (-0.201)*V7 + (-0.234)*V8 + (-0.128)*V9 + (-0.025)*V10 + (-0.142)*V11 + (-0.059)*V12 + 0.022*V13 + (-0.048)*V14 + 0.026*V15 + 0.101*V16 >= 0.596 - 1e-09),
    durative(turn_left)).
% condition 5: V = forward 0.012, turn_right -0.010, turn_left -0.003, stop 0.010
tr_rule(corner_trnet_sigmoid_0, 5,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.143)*V1 + 0.05*V2 + (-0.223)*V3 + 0.008*V4 + 0.004*V5 + (-0.091)*V6 + (-0.157)*V7 + (-0.081)*V8 + (-0.119)*V9 + (-0.065)*V10 + (-0.164)*V11 + (-0.008)*V12 + (-0.145)*V13 + (-0.065)*V14 + (-0.063)*V15 + 0.096*V16 >= 0.495 - 1e-09),
    durative(forward)).
% condition 6: V = forward 0.001, turn_right 0.023, turn_left -0.015, stop 0.003
tr_rule(corner_trnet_sigmoid_0, 6,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.174)*V1 + (-0.073)*V2 + 0.066*V3 + (-0.114)*V4 + (-0.15)*V5 + (-0.018)*V6 + (-0.093)*V7 + (-0.025)*V8 + (-0.204)*V9 + (-0.09)*V10 + (-0.039)*V11 + 0.012*V12 + (-0.174)*V13 + 0.096*V14 + (-0.116)*V15 + (-0.184)*V16 >= 0.559 - 1e-09),
    durative(turn_right)).
% condition 7: V = forward 0.001, turn_right -0.010, turn_left -0.016, stop -0.008
tr_rule(corner_trnet_sigmoid_0, 7,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.107)*V1 + 0.001*V2 + (-0.06)*V3 + 0.011*V4 + 0.021*V5 + (-0.009)*V6 + (-0.07)*V7 + 0.132*V8 + (-0.271)*V9 + (-0.216)*V10 + (-0.091)*V11 + (-0.154)*V12 + (-0.268)*V13 + (-0.091)*V14 + (-0.088)*V15 + (-0.258)*V16 >= 0.505 - 1e-09),
    durative(forward)).
% condition 8: V = forward 0.189, turn_right 0.177, turn_left 0.178, stop 0.236
tr_rule(corner_trnet_sigmoid_0, 8,
    (true),
    durative(stop)).
