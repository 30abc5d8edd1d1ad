% The office of Cocora et al. (2006), Fig. 3/4: the robot starts in the upper
% seminar room S and must find the entrance hall E.  From corridor F both
% corridor C and hallway H are plausible; C leads only to office O (a dead end
% for a corridor-following policy), H leads to E.  The paper gives no exact
% floor plan; the other rooms (lab, store, kitchen, meeting, library, office2,
% the lower seminar room s2) make it look like an office.  One floor.
world(office_fig3).

hPass(c).
main(e).
hPass(f).
hPass(h).
ro(kitchen).
ro(lab).
ro(library).
ro(meeting).
ro(o).
ro(office2).
ro(s).
ro(s2).
ro(store).

con(c, f).
con(c, o).
con(e, h).
con(e, s2).
con(f, h).
con(f, kitchen).
con(f, library).
con(f, meeting).
con(f, office2).
con(f, s).
con(h, lab).
con(h, store).

rect(c, 30.0, 10.0, 33.0, 23.0).
rect(e, 13.0, 0.0, 25.0, 8.0).
rect(f, 0.0, 20.0, 30.0, 23.0).
rect(h, 10.0, 0.0, 13.0, 20.0).
rect(kitchen, 13.0, 12.0, 22.0, 20.0).
rect(lab, 3.0, 10.0, 10.0, 20.0).
rect(library, 10.0, 23.0, 20.0, 30.0).
rect(meeting, 22.0, 12.0, 30.0, 20.0).
rect(o, 33.0, 10.0, 40.0, 16.0).
rect(office2, 20.0, 23.0, 30.0, 30.0).
rect(s, 0.0, 23.0, 10.0, 30.0).
rect(s2, 25.0, 0.0, 33.0, 8.0).
rect(store, 3.0, 0.0, 10.0, 10.0).

start(s).
