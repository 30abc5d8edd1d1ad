% T-R net on the corner world (100 teacher episodes, seed 0); inputs are ranges / range_max.
tr_program(corner_trnet_sigmoid_100).
% condition 1: V = forward 0.021, turn_right -0.000, turn_left -0.001, stop 0.026
tr_rule(corner_trnet_sigmoid_100, 1,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.113)*V1 + (-0.167)*V2 + (-0.067)*V3 + (-0.012)*V4 + 0.063*V5 + (-0.039)*V6 + (-0.107)*V7 + (-0.176)*V8 + (-0.041)*V9 + 0.051*V10 + (-0.066)*V11 + (-0.216)*V12 + (-0.189)*V13 + 0.08*V14 + (-0.029)*V15 + (-0.208)*V16 >= 0.675 - 1e-09),
    durative(stop)).
% condition 2: V = forward -0.001, turn_right -0.010, turn_left -0.002, stop 0.015
tr_rule(corner_trnet_sigmoid_100, 2,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.026)*V1 + (-0.132)*V2 + (-0.086)*V3 + (-0.081)*V4 + (-0.104)*V5 + 0.025*V6 + (-0.037)*V7 + (-0.121)*V8 + (-0.036)*V9 + 0.01*V10 + (-0.223)*V11 + (-0.087)*V12 + (-0.16)*V13 + (-0.071)*V14 + (-0.16)*V15 + (-0.017)*V16 >= 0.58 - 1e-09),
    durative(stop)).
% condition 3: V = forward 0.002, turn_right 0.026, turn_left 0.018, stop 0.004
tr_rule(corner_trnet_sigmoid_100, 3,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.029)*V1 + (-0.055)*V2 + (-0.132)*V3 + (-0.071)*V4 + (-0.14)*V5 + (-0.165)*V6 + (-0.01)*V7 + (-0.176)*V8 + 0.034*V9 + (-0.009)*V10 + (-0.272)*V11 + (-0.048)*V12 + (-0.187)*V13 + (-0.062)*V14 + (-0.033)*V15 + (-0.225)*V16 >= 0.52 - 1e-09),
    durative(turn_right)).
% condition 4: V = forward 0.440, turn_right 0.404, turn_left 0.394, stop 0.528
tr_rule(corner_trnet_sigmoid_100, 4,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), 0.089*V1 + 0.001*V2 + 0.171*V3 + 0.02*V4 + 0.23*V5 + 0.001*V6 + 0.061*V7 + 0.078*V8 + 0.331*V9 + 0.221*V10 + 0.367*V11 + 0.23*V12 + 0.291*V13 + 0.263*V14 + 0.066*V15 + 0.088*V16 >= 0.139 - 1e-09),
    durative(stop)).
% condition 5: V = forward -0.003, turn_right -0.011, turn_left -0.003, stop -0.011
tr_rule(corner_trnet_sigmoid_100, 5,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), 0.135*V1 + (-0.04)*V2 + 0.019*V3 + (-0.002)*V4 + 0.061*V5 + (-0.037)*V6 + (-0.015)*V7 + 0.024*V8 + 0.01*V9 + (-0.087)*V10 + 0.09*V11 + (-0.13)*V12 + (-0.12)*V13 + (-0.128)*V14 + 0.097*V15 + (-0.036)*V16 >= 0.413 - 1e-09),
    durative(turn_left)).
% condition 6: V = forward 0.008, turn_right 0.014, turn_left -0.003, stop 0.001
tr_rule(corner_trnet_sigmoid_100, 6,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.097)*V1 + (-0.114)*V2 + 0.042*V3 + (-0.106)*V4 + (-0.127)*V5 + 0.061*V6 + (-0.12)*V7 + (-0.032)*V8 + (-0.001)*V9 + (-0.045)*V10 + (-0.005)*V11 + 0.134*V12 + (-0.052)*V13 + (-0.126)*V14 + (-0.184)*V15 + (-0.02)*V16 >= 0.454 - 1e-09),
    durative(turn_right)).
% condition 7: V = forward 0.006, turn_right 0.000, turn_left -0.004, stop -0.007
tr_rule(corner_trnet_sigmoid_100, 7,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), (-0.035)*V1 + 0.027*V2 + (-0.047)*V3 + (-0.048)*V4 + (-0.073)*V5 + (-0.053)*V6 + 0.016*V7 + (-0.038)*V8 + 0.01*V9 + 0.19*V10 + 0.048*V11 + (-0.158)*V12 + 0.173*V13 + 0.035*V14 + (-0.094)*V15 + 0.091*V16 >= 0.451 - 1e-09),
    durative(forward)).
% condition 8: V = forward 0.018, turn_right -0.019, turn_left -0.009, stop -0.008
tr_rule(corner_trnet_sigmoid_100, 8,
    (true),
    durative(forward)).
