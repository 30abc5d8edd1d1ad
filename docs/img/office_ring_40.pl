% relnav world file: office_ring_40
world(office_ring_40).

main(entrance).
hPass(f0_e0).
ro(f0_e0_e).
ro(f0_e0_w).
hPass(f0_e1).
ro(f0_e1_e).
hPass(f0_n0).
hPass(f0_n1).
ro(f0_n1_n).
ro(f0_n1_nb).
hPass(f0_n2).
ro(f0_n2_n).
ro(f0_n2_s).
hPass(f0_n3).
ro(f0_n3_n).
ro(f0_n3_s).
hPass(f0_n4).
ro(f0_n4_n).
ro(f0_n4_nb).
hPass(f0_s0).
ro(f0_s0_s).
hPass(f0_s1).
ro(f0_s1_s).
hPass(f0_s2).
ro(f0_s2_n).
ro(f0_s2_s).
ro(f0_s2_sb).
hPass(f0_s3).
hPass(f0_s4).
ro(f0_s4_s).
ro(f0_s4_sb).
hPass(f0_w0).
ro(f0_w0_e).
ro(f0_w0_w).
hPass(f0_w1).
ro(f0_w1_e).
ro(f0_w1_eb).
ro(f0_w1_w).
ro(f0_w1_wb).
eExit(f0_x).

con(entrance, f0_s3).
con(f0_e0, f0_e0_e).
con(f0_e0, f0_e0_w).
con(f0_e0, f0_e1).
con(f0_e0, f0_s4).
con(f0_e1, f0_e1_e).
con(f0_e1, f0_n4).
con(f0_n0, f0_n1).
con(f0_n0, f0_w1).
con(f0_n0, f0_x).
con(f0_n1, f0_n1_n).
con(f0_n1, f0_n2).
con(f0_n1_n, f0_n1_nb).
con(f0_n2, f0_n2_n).
con(f0_n2, f0_n2_s).
con(f0_n2, f0_n3).
con(f0_n3, f0_n3_n).
con(f0_n3, f0_n3_s).
con(f0_n3, f0_n4).
con(f0_n4, f0_n4_n).
con(f0_n4_n, f0_n4_nb).
con(f0_s0, f0_s0_s).
con(f0_s0, f0_s1).
con(f0_s0, f0_w0).
con(f0_s1, f0_s1_s).
con(f0_s1, f0_s2).
con(f0_s2, f0_s2_n).
con(f0_s2, f0_s2_s).
con(f0_s2, f0_s3).
con(f0_s2_s, f0_s2_sb).
con(f0_s3, f0_s4).
con(f0_s4, f0_s4_s).
con(f0_s4_s, f0_s4_sb).
con(f0_w0, f0_w0_e).
con(f0_w0, f0_w0_w).
con(f0_w0, f0_w1).
con(f0_w1, f0_w1_e).
con(f0_w1, f0_w1_w).
con(f0_w1_e, f0_w1_eb).
con(f0_w1_w, f0_w1_wb).

floor(entrance, 0).
floor(f0_e0, 0).
floor(f0_e0_e, 0).
floor(f0_e0_w, 0).
floor(f0_e1, 0).
floor(f0_e1_e, 0).
floor(f0_n0, 0).
floor(f0_n1, 0).
floor(f0_n1_n, 0).
floor(f0_n1_nb, 0).
floor(f0_n2, 0).
floor(f0_n2_n, 0).
floor(f0_n2_s, 0).
floor(f0_n3, 0).
floor(f0_n3_n, 0).
floor(f0_n3_s, 0).
floor(f0_n4, 0).
floor(f0_n4_n, 0).
floor(f0_n4_nb, 0).
floor(f0_s0, 0).
floor(f0_s0_s, 0).
floor(f0_s1, 0).
floor(f0_s1_s, 0).
floor(f0_s2, 0).
floor(f0_s2_n, 0).
floor(f0_s2_s, 0).
floor(f0_s2_sb, 0).
floor(f0_s3, 0).
floor(f0_s4, 0).
floor(f0_s4_s, 0).
floor(f0_s4_sb, 0).
floor(f0_w0, 0).
floor(f0_w0_e, 0).
floor(f0_w0_w, 0).
floor(f0_w1, 0).
floor(f0_w1_e, 0).
floor(f0_w1_eb, 0).
floor(f0_w1_w, 0).
floor(f0_w1_wb, 0).
floor(f0_x, 0).

rect(entrance, 18.0, -8.0, 24.0, 0.0).
rect(f0_e0, 28.0, 2.0, 30.0, 8.0).
rect(f0_e0_e, 30.0, 2.0, 35.0, 8.0).
rect(f0_e0_w, 23.0, 2.0, 28.0, 8.0).
rect(f0_e1, 28.0, 8.0, 30.0, 14.0).
rect(f0_e1_e, 30.0, 8.0, 35.0, 14.0).
rect(f0_n0, 0.0, 14.0, 6.0, 16.0).
rect(f0_n1, 6.0, 14.0, 12.0, 16.0).
rect(f0_n1_n, 6.0, 16.0, 12.0, 21.0).
rect(f0_n1_nb, 6.0, 21.0, 12.0, 26.0).
rect(f0_n2, 12.0, 14.0, 18.0, 16.0).
rect(f0_n2_n, 12.0, 16.0, 18.0, 21.0).
rect(f0_n2_s, 12.0, 9.0, 18.0, 14.0).
rect(f0_n3, 18.0, 14.0, 24.0, 16.0).
rect(f0_n3_n, 18.0, 16.0, 24.0, 21.0).
rect(f0_n3_s, 18.0, 9.0, 24.0, 14.0).
rect(f0_n4, 24.0, 14.0, 30.0, 16.0).
rect(f0_n4_n, 24.0, 16.0, 30.0, 21.0).
rect(f0_n4_nb, 24.0, 21.0, 30.0, 26.0).
rect(f0_s0, 0.0, 0.0, 6.0, 2.0).
rect(f0_s0_s, 0.0, -5.0, 6.0, 0.0).
rect(f0_s1, 6.0, 0.0, 12.0, 2.0).
rect(f0_s1_s, 6.0, -5.0, 12.0, 0.0).
rect(f0_s2, 12.0, 0.0, 18.0, 2.0).
rect(f0_s2_n, 12.0, 2.0, 18.0, 7.0).
rect(f0_s2_s, 12.0, -5.0, 18.0, 0.0).
rect(f0_s2_sb, 12.0, -10.0, 18.0, -5.0).
rect(f0_s3, 18.0, 0.0, 24.0, 2.0).
rect(f0_s4, 24.0, 0.0, 30.0, 2.0).
rect(f0_s4_s, 24.0, -5.0, 30.0, 0.0).
rect(f0_s4_sb, 24.0, -10.0, 30.0, -5.0).
rect(f0_w0, 0.0, 2.0, 2.0, 8.0).
rect(f0_w0_e, 2.0, 2.0, 7.0, 8.0).
rect(f0_w0_w, -5.0, 2.0, 0.0, 8.0).
rect(f0_w1, 0.0, 8.0, 2.0, 14.0).
rect(f0_w1_e, 2.0, 8.0, 7.0, 14.0).
rect(f0_w1_eb, 7.0, 8.0, 12.0, 14.0).
rect(f0_w1_w, -5.0, 8.0, 0.0, 14.0).
rect(f0_w1_wb, -10.0, 8.0, -5.0, 14.0).
rect(f0_x, 2.0, 16.0, 4.0, 18.0).

start(f0_n3_n).
