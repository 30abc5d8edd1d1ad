% T-R program learned by Squish (classifier, willeke=False, model=logistic).
% N2, teacher set 1 (20 runs), seed 0, classifier
tr_program(corner_classifier).
% node 1: 20 vectors, depth 0, achieves goal
tr_rule(corner_classifier, 1,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.2176*V1 + -0.4154*V2 + -0.0646*V3 + 0.0628*V4 + -0.3618*V5 + -0.4389*V6 + -0.0352*V7 + 0.1486*V8 + -0.2317*V9 + 0.039*V10 + 0.1242*V11 + -0.5611*V12 + -0.2142*V13 + -0.1607*V14 + -1.0*V15 + -0.3404*V16 >= -3.897200001),
    nil).
% node 2: 403 vectors, depth 1, achieves node 1
tr_rule(corner_classifier, 2,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.3483*V1 + 1.0*V2 + -0.5506*V3 + -0.319*V4 + -0.1594*V5 + -0.3129*V6 + -0.8065*V7 + -0.1101*V8 + 0.1834*V9 + 0.6203*V10 + -0.3051*V11 + -0.2368*V12 + -0.1871*V13 + -0.1607*V14 + -0.5373*V15 + -0.0682*V16 >= -2.646700001),
    durative(forward)).
% node 3: 213 vectors, depth 2, achieves node 2
tr_rule(corner_classifier, 3,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.3362*V1 + -0.4682*V2 + -1.0*V3 + -0.4359*V4 + -0.2492*V5 + -0.232*V6 + -0.1927*V7 + -0.0929*V8 + -0.1252*V9 + 0.218*V10 + 0.1531*V11 + 0.0206*V12 + -0.0381*V13 + -0.1229*V14 + -0.0541*V15 + -0.1825*V16 >= -3.279200001),
    durative(turn_right)).
% node 4: 240 vectors, depth 3, achieves node 3
tr_rule(corner_classifier, 4,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -0.4858*V1 + 0.4304*V2 + -0.3875*V3 + -0.0339*V4 + 0.2807*V5 + -0.0661*V6 + -0.7804*V7 + 0.3483*V8 + 0.5623*V9 + 0.7732*V10 + -0.3128*V11 + 0.4877*V12 + -0.4909*V13 + -0.3479*V14 + -0.7475*V15 + 1.0*V16 >= 0.412799999),
    durative(forward)).
% node 5: 30 vectors, depth 4, achieves node 4
tr_rule(corner_classifier, 5,
    (val(s0, V1), val(s1, V2), val(s2, V3), val(s3, V4), val(s4, V5), val(s5, V6), val(s6, V7), val(s7, V8), val(s8, V9), val(s9, V10), val(s10, V11), val(s11, V12), val(s12, V13), val(s13, V14), val(s14, V15), val(s15, V16), -1.0*V1 + -0.5424*V2 + -0.6791*V3 + -0.4085*V4 + -0.2406*V5 + -0.6007*V6 + 0.7597*V7 + 0.1571*V8 + 0.4032*V9 + 0.4901*V10 + 0.0447*V11 + -0.9111*V12 + 0.3176*V13 + -0.7239*V14 + -0.1885*V15 + 0.0749*V16 >= -5.085000001),
    durative(turn_right)).
% node 6: 9 vectors, depth 5, achieves node 5
tr_rule(corner_classifier, 6,
    (true),
    durative(forward)).
