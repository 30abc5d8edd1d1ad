% E2 training building 2: a T-shaped clinic on one floor.  Two wings (h1, h2)
% meet the north corridor (v1, v2) at the junction j, the lobby (main) lies
% south of the junction; rooms off every corridor; exits at the west and
% north ends.
world(e2_train_2).

ro(a1).
ro(a2).
ro(a3).
ro(a4).
ro(a5).
ro(a6).
ro(a7).
ro(a8).
ro(b1).
ro(b2).
ro(b3).
ro(b4).
ro(b5).
ro(b6).
eExit(exit_n).
eExit(exit_w).
hPass(h1).
hPass(h2).
hPass(j).
main(lobby).
hPass(v1).
hPass(v2).

con(a1, h1).
con(a2, h1).
con(a3, h2).
con(a4, h2).
con(a5, h1).
con(a6, h1).
con(a7, h2).
con(a8, h2).
con(b1, v1).
con(b2, v1).
con(b3, b4).
con(b3, v2).
con(b4, v2).
con(b5, v2).
con(b6, v2).
con(exit_n, v2).
con(exit_w, h1).
con(h1, j).
con(h2, j).
con(j, lobby).
con(j, v1).
con(v1, v2).

rect(a1, 0.0, 0.0, 8.0, 10.0).
rect(a2, 8.0, 0.0, 15.0, 10.0).
rect(a3, 28.0, 0.0, 35.0, 10.0).
rect(a4, 35.0, 0.0, 43.0, 10.0).
rect(a5, 0.0, 13.0, 10.0, 20.0).
rect(a6, 10.0, 13.0, 20.0, 20.0).
rect(a7, 23.0, 13.0, 33.0, 20.0).
rect(a8, 33.0, 13.0, 43.0, 20.0).
rect(b1, 10.0, 20.0, 20.0, 28.0).
rect(b2, 23.0, 20.0, 33.0, 28.0).
rect(b3, 10.0, 28.0, 20.0, 36.0).
rect(b4, 10.0, 36.0, 20.0, 43.0).
rect(b5, 23.0, 28.0, 33.0, 36.0).
rect(b6, 23.0, 36.0, 33.0, 43.0).
rect(exit_n, 20.0, 43.0, 23.0, 46.0).
rect(exit_w, -3.0, 10.0, 0.0, 13.0).
rect(h1, 0.0, 10.0, 20.0, 13.0).
rect(h2, 23.0, 10.0, 43.0, 13.0).
rect(j, 20.0, 10.0, 23.0, 13.0).
rect(lobby, 15.0, 0.0, 28.0, 10.0).
rect(v1, 20.0, 13.0, 23.0, 28.0).
rect(v2, 20.0, 28.0, 23.0, 43.0).

start(b4).
