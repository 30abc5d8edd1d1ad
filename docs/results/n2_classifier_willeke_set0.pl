% T-R program learned by Squish (classifier, willeke=True, model=logistic).
% N2, teacher set 0 (20 runs), seed 0, classifier+willeke
tr_program(corner_classifier_willeke).
% node 1: 20 vectors, depth 0, achieves goal
tr_rule(corner_classifier_willeke, 1,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2191*V1 + -0.3347*V2 + -0.3532*V3 + -0.0066*V4 + -0.1048*V5 + -0.245*V6 + -0.3444*V7 + 0.1224*V8 + -0.7434*V9 + 0.2032*V10 + -0.2568*V11 + -0.3035*V12 + -0.0648*V13 + -0.2346*V14 + -1.0*V15 + -0.4266*V16 >= -4.844700001),
    nil).
% node 2: 370 vectors, depth 1, achieves node 1
tr_rule(corner_classifier_willeke, 2,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2304*V1 + 0.5285*V2 + 0.2209*V3 + 0.1767*V4 + 0.0865*V5 + -0.2006*V6 + -1.0*V7 + -0.1848*V8 + 0.0064*V9 + 0.0302*V10 + -0.5478*V11 + 0.0358*V12 + -0.5144*V13 + -0.2407*V14 + -0.3604*V15 + 0.0242*V16 >= -3.735300001),
    durative(forward)).
% node 3: 154 vectors, depth 2, achieves node 2
tr_rule(corner_classifier_willeke, 3,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.029*V1 + -0.4119*V2 + -1.0*V3 + -0.4837*V4 + -0.185*V5 + -0.0699*V6 + 0.103*V7 + -0.1271*V8 + -0.4041*V9 + -0.5916*V10 + 0.2888*V11 + 0.1393*V12 + 0.1002*V13 + -0.2242*V14 + -0.0801*V15 + -0.0123*V16 >= -3.759100001),
    durative(turn_right)).
% node 4: 171 vectors, depth 3, achieves node 3
tr_rule(corner_classifier_willeke, 4,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), 0.1384*V1 + 0.5292*V2 + 0.6628*V3 + 0.2416*V4 + 0.5707*V5 + 0.0692*V6 + -0.2025*V7 + 0.2554*V8 + 0.2072*V9 + 0.2547*V10 + 0.8491*V11 + 1.0*V12 + -0.6204*V13 + -0.3999*V14 + -0.7593*V15 + -0.3325*V16 >= 3.506499999),
    durative(forward)).
% node 5: 15 vectors, depth 4, achieves node 4
tr_rule(corner_classifier_willeke, 5,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.1033*V1 + -0.0504*V2 + -0.1984*V3 + -0.0973*V4 + -0.0965*V5 + -0.0926*V6 + -0.0843*V7 + 0.5254*V8 + -0.2491*V9 + -0.0998*V10 + 0.0151*V11 + -0.086*V12 + -1.0*V13 + 0.2544*V14 + -0.1915*V15 + -0.4026*V16 >= -3.612600001),
    durative(turn_right)).
% node 6: 4 vectors, depth 5, achieves node 5
tr_rule(corner_classifier_willeke, 6,
    (true),
    durative(forward)).
