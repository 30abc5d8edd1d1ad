% Key layout as ACE's own bongard example writes it: load(key), a predict/1
% target and no classes/1 (the classes are the values of bongard/2's class
% argument, in order of first appearance: neg, then pos).
load(key).
talking(0).
predict(bongard(+B,-C)).
typed_language(yes).
type(bongard(pic,class)).
type(triangle(pic,obj)).
type(square(pic,obj)).
type(circle(pic,obj)).
type(in(pic,obj,obj)).
type(config(pic,obj,dir)).
rmode(5: triangle(+P,+-S)).
rmode(5: square(+P,+-S)).
rmode(5: circle(+P,+-S)).
rmode(5: in(+P,+S1,+-S2)).
rmode(5: config(+P,+S,#)).
minimal_cases(1).
