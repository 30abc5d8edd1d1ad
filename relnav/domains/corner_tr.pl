% Hand-written corner-finding T-R program (Nilsson 2000, §VII-B; experiment N2).
% Percepts: val(sK, Range) for the 16 range beams, beam 0 ahead, counter-clockwise
% (beam 4 points left, beam 12 right); see relnav/sim/corner.py.
%
%   Goal:     a wall closer than 0.6 m straight ahead (beam 0) and one closer than 0.7 m on the left,
%             parallel to the robot (beams 2 and 6 agree): a corner (stop).
%   Blocked:  something closer than 0.5 m ahead -> turn right.
%   Turning:  a wall close on the left (beams 3, 4) that is nearer ahead-left (beam 2)
%             than behind-left (beam 6): the turn is not finished -> keep turning.
%   Else:     move forward.
tr_program(find_corner).
tr_doc(find_corner, "Move forward; turn right when blocked; stop in a corner.").
tr_rule(find_corner, 1,
    ( val(s0, F), F < 0.6, val(s4, L), L < 0.7, val(s2, P), val(s6, Q), abs(P - Q) < 0.2 ),
    nil).
tr_rule(find_corner, 2,
    ( val(s15, A), val(s0, B), val(s1, C), F is min(A, min(B, C)), F < 0.5 ),
    durative(turn_right)).
tr_rule(find_corner, 3,
    ( val(s2, P), val(s6, Q), val(s3, L3), val(s4, L4), L is min(L3, L4),
      P < 0.75, L < 1.0, P < Q - 0.05 ),
    durative(turn_right)).
tr_rule(find_corner, 4, true, durative(forward)).
