% E2 test building (unseen in training): a courtyard building on one floor.
% A ring of four corridors (s_c, e_c, n_c, w_c) around the courtyard, rooms
% outside the ring and two on the courtyard side, the lobby (main) south of
% s_c, an exit at the west end of n_c.  From the north two shortest routes.
world(e2_test).

hPass(e_c).
eExit(exit).
ro(i1).
ro(i2).
main(lobby).
hPass(n_c).
ro(r1).
ro(r10).
ro(r11).
ro(r2).
ro(r3).
ro(r4).
ro(r5).
ro(r6).
ro(r7).
ro(r8).
ro(r9).
hPass(s_c).
hPass(w_c).

con(e_c, n_c).
con(e_c, r3).
con(e_c, r4).
con(e_c, r5).
con(e_c, s_c).
con(exit, n_c).
con(i1, s_c).
con(i2, n_c).
con(lobby, s_c).
con(n_c, r6).
con(n_c, r7).
con(n_c, r8).
con(n_c, w_c).
con(r1, s_c).
con(r10, w_c).
con(r11, w_c).
con(r2, s_c).
con(r9, w_c).
con(s_c, w_c).

rect(e_c, 27.0, 13.0, 30.0, 37.0).
rect(exit, -3.0, 37.0, 0.0, 40.0).
rect(i1, 3.0, 13.0, 12.0, 20.0).
rect(i2, 18.0, 30.0, 27.0, 37.0).
rect(lobby, 10.0, 0.0, 20.0, 10.0).
rect(n_c, 0.0, 37.0, 30.0, 40.0).
rect(r1, 0.0, 0.0, 10.0, 10.0).
rect(r10, -8.0, 20.0, 0.0, 30.0).
rect(r11, -8.0, 30.0, 0.0, 37.0).
rect(r2, 20.0, 0.0, 30.0, 10.0).
rect(r3, 30.0, 10.0, 38.0, 20.0).
rect(r4, 30.0, 20.0, 38.0, 30.0).
rect(r5, 30.0, 30.0, 38.0, 40.0).
rect(r6, 0.0, 40.0, 10.0, 48.0).
rect(r7, 10.0, 40.0, 20.0, 48.0).
rect(r8, 20.0, 40.0, 30.0, 48.0).
rect(r9, -8.0, 10.0, 0.0, 20.0).
rect(s_c, 0.0, 10.0, 30.0, 13.0).
rect(w_c, 0.0, 13.0, 3.0, 37.0).

start(r8).
