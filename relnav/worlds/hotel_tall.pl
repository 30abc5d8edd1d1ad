% A hotel with three floors (0 = ground).  One corridor per floor; a staircase
% at the west end and an elevator at the east end serve all floors (one vPass
% place each, floor/2 for every floor served).  The lobby (main) is on the
% ground floor; emergency exits on floors 0 and 2.  Floors share one footprint.
world(hotel_tall).

eExit(exit0).
eExit(exit2).
hPass(hall0).
hPass(hall1).
hPass(hall2).
ro(kitchen).
vPass(lift).
main(lobby).
ro(office0).
ro(r101).
ro(r102).
ro(r103).
ro(r104).
ro(r105).
ro(r201).
ro(r202).
ro(r203).
ro(r204).
ro(restaurant).
vPass(stairs).

con(exit0, hall0).
con(exit2, hall2).
con(hall0, kitchen).
con(hall0, lift).
con(hall0, lobby).
con(hall0, restaurant).
con(hall0, stairs).
con(hall1, lift).
con(hall1, r101).
con(hall1, r102).
con(hall1, r103).
con(hall1, r104).
con(hall1, r105).
con(hall1, stairs).
con(hall2, lift).
con(hall2, r201).
con(hall2, r202).
con(hall2, r203).
con(hall2, r204).
con(hall2, stairs).
con(kitchen, restaurant).
con(lobby, office0).

floor(exit0, 0).
floor(exit2, 2).
floor(hall0, 0).
floor(hall1, 1).
floor(hall2, 2).
floor(kitchen, 0).
floor(lift, 0).
floor(lift, 1).
floor(lift, 2).
floor(lobby, 0).
floor(office0, 0).
floor(r101, 1).
floor(r102, 1).
floor(r103, 1).
floor(r104, 1).
floor(r105, 1).
floor(r201, 2).
floor(r202, 2).
floor(r203, 2).
floor(r204, 2).
floor(restaurant, 0).
floor(stairs, 0).
floor(stairs, 1).
floor(stairs, 2).

rect(exit0, 22.0, 0.0, 28.0, 6.0).
rect(exit2, 24.0, 0.0, 28.0, 6.0).
rect(hall0, 4.0, 6.0, 28.0, 8.0).
rect(hall1, 4.0, 6.0, 28.0, 8.0).
rect(hall2, 4.0, 6.0, 28.0, 8.0).
rect(kitchen, 16.0, 8.0, 28.0, 14.0).
rect(lift, 28.0, 6.0, 32.0, 10.0).
rect(lobby, 10.0, 0.0, 22.0, 6.0).
rect(office0, 4.0, 0.0, 10.0, 6.0).
rect(r101, 4.0, 0.0, 12.0, 6.0).
rect(r102, 12.0, 0.0, 20.0, 6.0).
rect(r103, 20.0, 0.0, 28.0, 6.0).
rect(r104, 4.0, 8.0, 16.0, 14.0).
rect(r105, 16.0, 8.0, 28.0, 14.0).
rect(r201, 4.0, 0.0, 14.0, 6.0).
rect(r202, 14.0, 0.0, 24.0, 6.0).
rect(r203, 4.0, 8.0, 16.0, 14.0).
rect(r204, 16.0, 8.0, 28.0, 14.0).
rect(restaurant, 4.0, 8.0, 16.0, 14.0).
rect(stairs, 0.0, 6.0, 4.0, 10.0).

start(r204).
