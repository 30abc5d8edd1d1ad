% T-R program learned by Squish (classifier, willeke=True, model=logistic).
% N2, teacher set 1 (20 runs), seed 0, classifier+willeke
tr_program(corner_classifier_willeke).
% node 1: 20 vectors, depth 0, achieves goal
tr_rule(corner_classifier_willeke, 1,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2176*V1 + -0.4154*V2 + -0.0646*V3 + 0.0628*V4 + -0.3618*V5 + -0.4389*V6 + -0.0352*V7 + 0.1486*V8 + -0.2317*V9 + 0.039*V10 + 0.1242*V11 + -0.5611*V12 + -0.2142*V13 + -0.1607*V14 + -1.0*V15 + -0.3404*V16 >= -3.897200001),
    nil).
% node 2: 403 vectors, depth 1, achieves node 1
tr_rule(corner_classifier_willeke, 2,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2231*V1 + 0.4326*V2 + 0.3401*V3 + -0.2296*V4 + 0.2312*V5 + -0.0856*V6 + -1.0*V7 + -0.033*V8 + 0.1847*V9 + 0.2929*V10 + 0.0445*V11 + -0.2109*V12 + -0.1712*V13 + -0.0669*V14 + -0.4045*V15 + 0.247*V16 >= -0.890700001),
    durative(forward)).
% node 3: 213 vectors, depth 2, achieves node 2
tr_rule(corner_classifier_willeke, 3,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2067*V1 + -0.5803*V2 + -1.0*V3 + -0.3964*V4 + -0.0907*V5 + -0.174*V6 + -0.1488*V7 + -0.0853*V8 + -0.2769*V9 + 0.1769*V10 + 0.1321*V11 + -0.013*V12 + 0.0094*V13 + -0.0743*V14 + -0.0071*V15 + -0.019*V16 >= -2.885200001),
    durative(turn_right)).
% node 4: 240 vectors, depth 3, achieves node 3
tr_rule(corner_classifier_willeke, 4,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2106*V1 + 0.4691*V2 + -0.3564*V3 + 0.0242*V4 + 0.4181*V5 + 0.0138*V6 + -0.879*V7 + 0.4004*V8 + 0.8663*V9 + 0.7925*V10 + -0.3008*V11 + 0.6096*V12 + -0.7145*V13 + -0.1698*V14 + -0.9286*V15 + 1.0*V16 >= 1.753599999),
    durative(forward)).
% node 5: 30 vectors, depth 4, achieves node 4
tr_rule(corner_classifier_willeke, 5,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -1.0*V1 + -0.5424*V2 + -0.6791*V3 + -0.4085*V4 + -0.2406*V5 + -0.6007*V6 + 0.7597*V7 + 0.1571*V8 + 0.4032*V9 + 0.4901*V10 + 0.0447*V11 + -0.9111*V12 + 0.3176*V13 + -0.7239*V14 + -0.1885*V15 + 0.0749*V16 >= -5.085000001),
    durative(turn_right)).
% node 6: 9 vectors, depth 5, achieves node 5
tr_rule(corner_classifier_willeke, 6,
    (true),
    durative(forward)).
