% T-R program learned by Squish (classifier, willeke=False, model=logistic).
% N2, teacher set 0 (20 runs), seed 0, classifier
tr_program(corner_classifier).
% node 1: 20 vectors, depth 0, achieves goal
tr_rule(corner_classifier, 1,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2191*V1 + -0.3347*V2 + -0.3532*V3 + -0.0066*V4 + -0.1048*V5 + -0.245*V6 + -0.3444*V7 + 0.1224*V8 + -0.7434*V9 + 0.2032*V10 + -0.2568*V11 + -0.3035*V12 + -0.0648*V13 + -0.2346*V14 + -1.0*V15 + -0.4266*V16 >= -4.844700001),
    nil).
% node 2: 370 vectors, depth 1, achieves node 1
tr_rule(corner_classifier, 2,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.4179*V1 + 0.8154*V2 + -0.2021*V3 + -0.1926*V4 + -0.3226*V5 + -0.5581*V6 + -0.6981*V7 + -0.3834*V8 + -0.4229*V9 + 0.5489*V10 + -1.0*V11 + -0.2404*V12 + -0.6558*V13 + -0.4726*V14 + -0.3417*V15 + -0.3013*V16 >= -7.252300001),
    durative(forward)).
% node 3: 154 vectors, depth 2, achieves node 2
tr_rule(corner_classifier, 3,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2621*V1 + -0.4489*V2 + -1.0*V3 + -0.611*V4 + -0.2958*V5 + -0.287*V6 + -0.0891*V7 + -0.4475*V8 + 0.2177*V9 + 0.4019*V10 + 0.4458*V11 + 0.0031*V12 + 0.0422*V13 + -0.2659*V14 + -0.0944*V15 + -0.2871*V16 >= -2.754900001),
    durative(turn_right)).
% node 4: 171 vectors, depth 3, achieves node 3
tr_rule(corner_classifier, 4,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), 0.1395*V1 + 0.6107*V2 + 0.5406*V3 + 0.2619*V4 + 0.5106*V5 + 0.0623*V6 + -0.3125*V7 + 0.7794*V8 + -0.1087*V9 + 0.1544*V10 + 0.6527*V11 + 1.0*V12 + -0.618*V13 + -0.3903*V14 + -0.7677*V15 + -0.4248*V16 >= 2.960899999),
    durative(forward)).
% node 5: 15 vectors, depth 4, achieves node 4
tr_rule(corner_classifier, 5,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.1033*V1 + -0.0504*V2 + -0.1984*V3 + -0.0973*V4 + -0.0965*V5 + -0.0926*V6 + -0.0843*V7 + 0.5254*V8 + -0.2491*V9 + -0.0998*V10 + 0.0151*V11 + -0.086*V12 + -1.0*V13 + 0.2544*V14 + -0.1915*V15 + -0.4026*V16 >= -3.612600001),
    durative(turn_right)).
% node 6: 4 vectors, depth 5, achieves node 5
tr_rule(corner_classifier, 6,
    (true),
    durative(forward)).
