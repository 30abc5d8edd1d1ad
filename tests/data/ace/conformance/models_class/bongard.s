% The same pictures in ACE's models layout: the class is a bare atom of
% classes/1 inside each model, and ACE's program keeps its class/1 form.
load(models).
talking(0).
classes([pos,neg]).
typed_language(yes).
type(triangle(obj)).
type(square(obj)).
type(circle(obj)).
type(in(obj,obj)).
type(config(obj,dir)).
rmode(5: triangle(+-S)).
rmode(5: square(+-S)).
rmode(5: circle(+-S)).
rmode(5: in(+S1,+-S2)).
rmode(5: config(+S,#)).
minimal_cases(1).
