# A drive-by-wire command (controller -> sim or CAN bridge), or what the driver did.
Header header
float64 steering_rad   # road-wheel angle, + left
float64 pedal_pct      # accelerator 0..100
float64 brake_pct      # brake 0..100
uint8 GEAR_PARK=0
uint8 GEAR_REVERSE=1
uint8 GEAR_NEUTRAL=2
uint8 GEAR_DRIVE=3
uint8 gear
string mode            # MANUAL, AUTO, EMERGENCY_STOP, PARKED
