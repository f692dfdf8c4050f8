Header header
ParkingSpace[] spaces
