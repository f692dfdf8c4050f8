# Parking lot description (format: maps/README.md). Poses are of the rear axle;
# a space's yaw is the heading of a van parked forward-in.
name: parking_lot
map: parking_lot.yaml
space_crossing: allow
neighbour_mouth_m: 1
crossing_cost_per_m: 10
entrance: {x: 7, y: 9.5, yaw: 0}
aisles:
  - {id: approach_road, width_m: 6, centerline: [[3, 43], [3, 9.5], [6, 9.5]]}
  - {id: aisle_1, width_m: 7, centerline: [[6, 9.5], [61, 9.5]]}
  - {id: aisle_2, width_m: 7, centerline: [[10, 27.5], [61, 27.5]]}
  - {id: north_lane, width_m: 5.5, centerline: [[10, 39.25], [61, 39.25]]}
  - {id: west_connector, width_m: 7, centerline: [[10, 0.5], [10, 44.5]]}
  - {id: east_connector, width_m: 7, centerline: [[61, 0.5], [61, 44.5]]}
spaces:
  - {id: A01, type: perpendicular, x: 15.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A02, type: perpendicular, x: 17.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A03, type: perpendicular, x: 20.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A04, type: perpendicular, x: 22.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A05, type: perpendicular, x: 25.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A06, type: perpendicular, x: 27.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A07, type: perpendicular, x: 30.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A08, type: perpendicular, x: 32.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A09, type: perpendicular, x: 35.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A10, type: perpendicular, x: 37.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A11, type: perpendicular, x: 40.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A12, type: perpendicular, x: 42.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A13, type: perpendicular, x: 45.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A14, type: perpendicular, x: 47.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: A15, type: perpendicular, x: 50.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A16, type: perpendicular, x: 52.75, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: A17, type: perpendicular, x: 55.25, y: 3.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B01, type: perpendicular, x: 15.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B02, type: perpendicular, x: 17.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B03, type: perpendicular, x: 20.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B04, type: perpendicular, x: 22.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B05, type: perpendicular, x: 25.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B06, type: perpendicular, x: 27.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B07, type: perpendicular, x: 30.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B08, type: perpendicular, x: 32.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B09, type: perpendicular, x: 35.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B10, type: perpendicular, x: 37.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B11, type: perpendicular, x: 40.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B12, type: perpendicular, x: 42.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B13, type: perpendicular, x: 45.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B14, type: perpendicular, x: 47.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B15, type: perpendicular, x: 50.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: B16, type: perpendicular, x: 52.75, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: B17, type: perpendicular, x: 55.25, y: 15.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C01, type: perpendicular, x: 15.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C02, type: perpendicular, x: 17.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C03, type: perpendicular, x: 20.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C04, type: perpendicular, x: 22.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C05, type: perpendicular, x: 25.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C06, type: perpendicular, x: 27.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C07, type: perpendicular, x: 30.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C08, type: perpendicular, x: 32.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C09, type: perpendicular, x: 35.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C10, type: perpendicular, x: 37.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C11, type: perpendicular, x: 40.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C12, type: perpendicular, x: 42.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C13, type: perpendicular, x: 45.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C14, type: perpendicular, x: 47.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: C15, type: perpendicular, x: 50.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C16, type: perpendicular, x: 52.75, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: C17, type: perpendicular, x: 55.25, y: 21.25, yaw: -1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: D01, type: perpendicular, x: 15.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D02, type: perpendicular, x: 17.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: D03, type: perpendicular, x: 20.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D04, type: perpendicular, x: 22.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: D05, type: perpendicular, x: 25.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D06, type: perpendicular, x: 27.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D07, type: perpendicular, x: 30.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D08, type: perpendicular, x: 32.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: D09, type: perpendicular, x: 35.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D10, type: perpendicular, x: 37.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D11, type: perpendicular, x: 40.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D12, type: perpendicular, x: 42.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D13, type: perpendicular, x: 45.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D14, type: perpendicular, x: 47.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: D15, type: perpendicular, x: 50.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: D16, type: perpendicular, x: 52.75, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: true}
  - {id: D17, type: perpendicular, x: 55.25, y: 33.75, yaw: 1.570796327, length_m: 5.5, width_m: 2.5, occupied: false}
  - {id: P1, type: parallel, x: 17, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: false}
  - {id: P2, type: parallel, x: 23, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: false}
  - {id: P3, type: parallel, x: 29, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: true}
  - {id: P4, type: parallel, x: 35, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: false}
  - {id: P5, type: parallel, x: 41, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: true}
  - {id: P6, type: parallel, x: 47, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: false}
  - {id: P7, type: parallel, x: 53, y: 43.25, yaw: 0, length_m: 6, width_m: 2.5, occupied: false}
