% relnav language bias for navigation policies (Cocora et al. 2006, Fig. 2).
%
% An ACE settings file (data: read by relnav's safe reader, never run).
% Examples are local interpretations of a place: in/1, the place's label,
% con/2 to every neighbour, the neighbours' labels and floor/2 facts; the
% class is the name of the abstract action taken (gotoRHP, gotoVPLC, ...).
% Background knowledge: lowestconnected/2 and lowest_floor/2 of the
% navigation domain (relnav/domains/navigation.pl).  No classes/1: the
% classes are the action names found in the traces.

typed_language(yes).

type(in(place)).
type(ro(place)).
type(hPass(place)).
type(vPass(place)).
type(eExit(place)).
type(main(place)).
type(con(place, place)).
type(floor(place, level)).
type(lowestconnected(place, place)).

% Where am I: the robot's place and its label, as one test.
rmode(1: (in(-R), ro(R))).
rmode(1: (in(-R), hPass(R))).
rmode(1: (in(-R), vPass(R))).
rmode(1: (in(-R), eExit(R))).

% What is behind my doors, and the way down (background knowledge).  Modes
% in file order break ties between equally good tests, so the order is part
% of the bias: corridors first, then lowestconnected/2, as in Fig. 2.
rmode(2: (con(+R, -R1), hPass(R1))).
rmode(1: lowestconnected(+R, -R1)).
rmode(2: (con(+R, -R1), main(R1))).
rmode(2: (con(+R, -R1), vPass(R1))).
rmode(2: (con(+R, -R1), ro(R1))).
rmode(2: (con(+R, -R1), eExit(R1))).

minimal_cases(1).
heuristic(gainratio).
