% A second office: an L of two corridors (corr_a west-east, corr_b south-north)
% plus a short corridor corr_c, rooms off all three, the foyer (main) off
% corr_a and a fire exit at the north end of corr_b.  One floor.
world(office_a).

ro(a1).
ro(a2).
ro(a3).
ro(a4).
ro(a5).
ro(b1).
ro(b2).
ro(b3).
ro(b4).
ro(b5).
ro(b6).
ro(c1).
ro(c2).
ro(c3).
hPass(corr_a).
hPass(corr_b).
hPass(corr_c).
eExit(fire_exit).
main(foyer).

con(a1, corr_a).
con(a2, corr_a).
con(a3, corr_a).
con(a4, corr_a).
con(a5, corr_a).
con(b1, b2).
con(b1, corr_b).
con(b2, corr_b).
con(b3, corr_b).
con(b4, corr_b).
con(b5, corr_b).
con(b6, corr_b).
con(c1, corr_c).
con(c2, corr_c).
con(c3, corr_c).
con(corr_a, corr_b).
con(corr_a, foyer).
con(corr_b, corr_c).
con(corr_b, fire_exit).

rect(a1, 0.0, 0.0, 10.0, 10.0).
rect(a2, 22.0, 0.0, 30.0, 10.0).
rect(a3, 3.0, 13.0, 12.0, 20.0).
rect(a4, 12.0, 13.0, 21.0, 20.0).
rect(a5, 21.0, 13.0, 30.0, 20.0).
rect(b1, 33.0, 10.0, 40.0, 18.0).
rect(b2, 33.0, 18.0, 40.0, 26.0).
rect(b3, 33.0, 26.0, 40.0, 34.0).
rect(b4, 33.0, 34.0, 40.0, 40.0).
rect(b5, 22.0, 20.0, 30.0, 28.0).
rect(b6, 22.0, 28.0, 30.0, 36.0).
rect(c1, 10.0, 39.0, 20.0, 46.0).
rect(c2, 20.0, 39.0, 30.0, 46.0).
rect(c3, 10.0, 28.0, 22.0, 36.0).
rect(corr_a, 0.0, 10.0, 30.0, 13.0).
rect(corr_b, 30.0, 10.0, 33.0, 40.0).
rect(corr_c, 10.0, 36.0, 30.0, 39.0).
rect(fire_exit, 30.0, 40.0, 33.0, 43.0).
rect(foyer, 10.0, 0.0, 22.0, 10.0).

start(c1).
