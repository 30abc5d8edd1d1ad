% Hotel h of Cocora et al. (2006), Fig. 1: the robot in room r5 must find the
% main entrance r1.  Labels and doors exactly as in the paper.  The paper gives
% no floors; these make r2 and r6 stairs from the upper floor (r3, r4, r5) down
% to the entrance hall, so that lowestconnected/2 of Fig. 2 is meaningful.
world(hotel_h).

main(r1).
vPass(r2).
eExit(r3).
hPass(r4).
ro(r5).
vPass(r6).

con(r1, r2).
con(r1, r6).
con(r2, r3).
con(r2, r4).
con(r4, r5).
con(r4, r6).

floor(r1, 0).
floor(r2, 0).
floor(r2, 1).
floor(r3, 1).
floor(r4, 1).
floor(r5, 1).
floor(r6, 0).
floor(r6, 1).

rect(r1, 0.0, 0.0, 12.0, 4.0).
rect(r2, 0.0, 4.0, 2.0, 8.0).
rect(r3, 0.0, 8.0, 2.0, 10.0).
rect(r4, 2.0, 6.0, 10.0, 8.0).
rect(r5, 4.0, 8.0, 10.0, 12.0).
rect(r6, 10.0, 4.0, 12.0, 8.0).

start(r5).
