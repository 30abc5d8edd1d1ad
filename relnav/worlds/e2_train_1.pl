% E2 training building 1: a two-storey teaching building.  A straight corridor
% (segments w, m, e) on each floor with rooms on both sides; the entrance hall
% below the middle segment of the ground floor; one staircase joins the
% middle segments; a fire exit at the east end of the upper corridor.
world(e2_train_1).

hPass(e0).
hPass(e1).
eExit(fire).
ro(g1).
ro(g2).
ro(g3).
ro(g4).
ro(g5).
ro(g6).
ro(g7).
ro(g8).
main(hall).
hPass(m0).
hPass(m1).
vPass(stairs).
ro(u1).
ro(u2).
ro(u3).
ro(u4).
ro(u5).
ro(u6).
hPass(w0).
hPass(w1).
ro(wc).

con(e0, g3).
con(e0, g4).
con(e0, g7).
con(e0, m0).
con(e1, fire).
con(e1, m1).
con(e1, u3).
con(e1, u6).
con(g1, w0).
con(g2, w0).
con(g5, w0).
con(g6, m0).
con(g8, m0).
con(hall, m0).
con(m0, stairs).
con(m0, w0).
con(m0, wc).
con(m1, stairs).
con(m1, u2).
con(m1, u5).
con(m1, w1).
con(u1, w1).
con(u4, w1).

floor(e0, 0).
floor(e1, 1).
floor(fire, 1).
floor(g1, 0).
floor(g2, 0).
floor(g3, 0).
floor(g4, 0).
floor(g5, 0).
floor(g6, 0).
floor(g7, 0).
floor(g8, 0).
floor(hall, 0).
floor(m0, 0).
floor(m1, 1).
floor(stairs, 0).
floor(stairs, 1).
floor(u1, 1).
floor(u2, 1).
floor(u3, 1).
floor(u4, 1).
floor(u5, 1).
floor(u6, 1).
floor(w0, 0).
floor(w1, 1).
floor(wc, 0).

rect(e0, 30.0, 10.0, 45.0, 13.0).
rect(e1, 30.0, 10.0, 45.0, 13.0).
rect(fire, 45.0, 10.0, 48.0, 13.0).
rect(g1, 0.0, 0.0, 8.0, 10.0).
rect(g2, 8.0, 0.0, 15.0, 10.0).
rect(g3, 30.0, 0.0, 38.0, 10.0).
rect(g4, 38.0, 0.0, 45.0, 10.0).
rect(g5, 0.0, 13.0, 15.0, 20.0).
rect(g6, 19.0, 13.0, 30.0, 20.0).
rect(g7, 30.0, 13.0, 45.0, 20.0).
rect(g8, 27.0, 0.0, 30.0, 10.0).
rect(hall, 18.0, 0.0, 27.0, 10.0).
rect(m0, 15.0, 10.0, 30.0, 13.0).
rect(m1, 15.0, 10.0, 30.0, 13.0).
rect(stairs, 15.0, 13.0, 19.0, 20.0).
rect(u1, 0.0, 0.0, 15.0, 10.0).
rect(u2, 15.0, 0.0, 30.0, 10.0).
rect(u3, 30.0, 0.0, 45.0, 10.0).
rect(u4, 0.0, 13.0, 15.0, 20.0).
rect(u5, 19.0, 13.0, 30.0, 20.0).
rect(u6, 30.0, 13.0, 45.0, 20.0).
rect(w0, 0.0, 10.0, 15.0, 13.0).
rect(w1, 0.0, 10.0, 15.0, 13.0).
rect(wc, 15.0, 0.0, 18.0, 10.0).

start(u6).
