% T-R program learned by Squish (classifier, willeke=True, model=logistic).
% N1, 5 teacher runs, seed 0
tr_program(squish_classifier).
% node 1: 5 vectors, depth 0, achieves goal
tr_rule(squish_classifier, 1,
    (val(grabbing, V1), val(at_bar, V2), val(facing_bar, V3), val(on_midline, V4), val(ccwb, V6), val(ccwg, V7), 1.0*V1 + 0.0222*V2 + -0.0029*V3 + 0.0001*V4 + -0.0006*V6 + 0.0005*V7 >= 0.127099999),
    nil).
% node 2: 5 vectors, depth 1, achieves node 1
tr_rule(squish_classifier, 2,
    (val(at_bar, V2), val(facing_bar, V3), val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), val(ccwg, V7), 1.0*V2 + 0.002*V3 + -0.0003*V4 + 0.0004*V5 + 0.0002*V6 + -0.0009*V7 >= 0.128399999),
    ballistic(grab)).
% node 3: 142 vectors, depth 2, achieves node 2
tr_rule(squish_classifier, 3,
    (val(facing_bar, V3), val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), val(ccwg, V7), 1.0*V3 + 0.271*V4 + -0.3057*V5 + -0.1481*V6 + 0.1862*V7 >= 0.610499999),
    durative(move)).
% node 4: 123 vectors, depth 3, achieves node 3
tr_rule(squish_classifier, 4,
    (val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), val(ccwg, V7), 0.986*V4 + 0.1911*V5 + -1.0*V6 + 0.4743*V7 >= 0.636399999),
    durative(turn_cw)).
% node 5: 79 vectors, depth 3, achieves node 3
tr_rule(squish_classifier, 5,
    (val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), val(ccwg, V7), 1.0*V4 + 0.046*V5 + 0.9471*V6 + -0.1423*V7 >= 1.465899999),
    durative(turn_ccw)).
% node 6: 61 vectors, depth 4, achieves node 4
tr_rule(squish_classifier, 6,
    (val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), -0.4441*V4 + 1.0*V5 + -0.7521*V6 >= 0.502799999),
    durative(move)).
% node 7: 106 vectors, depth 4, achieves node 5
tr_rule(squish_classifier, 7,
    (val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), val(ccwg, V7), -0.4253*V4 + 1.0*V5 + 0.6954*V6 + 0.203*V7 >= 1.250199999),
    durative(move)).
% node 8: 156 vectors, depth 5, achieves node 6
tr_rule(squish_classifier, 8,
    (val(on_midline, V4), val(facing_midline, V5), val(ccwb, V6), -0.8258*V4 + -1.0*V5 + -0.8224*V6 >= -1.325500001),
    durative(turn_cw)).
% node 9: 58 vectors, depth 5, achieves node 7
tr_rule(squish_classifier, 9,
    (val(facing_midline, V5), val(ccwb, V6), -1.0*V5 + 0.931*V6 >= -0.448800001),
    durative(turn_cw)).
