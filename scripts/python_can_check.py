#!/usr/bin/env python3
"""python-can (an independent socketcand client) on autodrive's canhub bus.

Usage: python_can_check.py AUTODRIVE DBC
Starts `autodrive canhub` on a free port and `autodrive can echo` (the rig's
side) on it; python-can joins the bus, sends STEER_CMD frames that cantools
encodes (counter and CRC-8 J1850 computed here), and must receive EPS_STATUS
answers at the commanded angles.
"""
import socket
import subprocess
import sys
import time

import can
import cantools


def crc8_j1850(data):
    crc = 0xFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def main():
    autodrive, dbc_file = sys.argv[1], sys.argv[2]
    db = cantools.database.load_file(dbc_file)
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    hub = subprocess.Popen([autodrive, "canhub", "--port", str(port), "--seconds", "30"], stdout=subprocess.PIPE)
    try:
        hub.stdout.readline()  # "canhub: ... on host:port" once it listens
        n = 20
        echo = subprocess.Popen([autodrive, "can", "echo", "--dbc", dbc_file, "--port", str(port),
                                 "--frames", str(n), "--timeout", "10"])
        time.sleep(0.5)  # the echo client joins the bus
        bus = can.Bus(interface="socketcand", host="127.0.0.1", port=port, channel="can0")
        cmd, status = db.get_message_by_name("STEER_CMD"), db.get_message_by_name("EPS_STATUS")
        try:
            for i in range(n):
                angle = round(-0.5 + 0.05 * i, 3)
                data = bytearray(cmd.encode({"SteerAngleCmd": angle, "SteerRateLimit": 0.6, "Enable": 1,
                                             "Counter": i % 16, "Crc": 0}))
                data[7] = crc8_j1850(data[:7])
                bus.send(can.Message(arbitration_id=cmd.frame_id, data=data, is_extended_id=False))
                deadline = time.time() + 5
                while True:
                    msg = bus.recv(timeout=max(0.0, deadline - time.time()))
                    if msg is None:
                        sys.exit(f"no EPS_STATUS answer to STEER_CMD {i}")
                    if msg.arbitration_id == status.frame_id:
                        break
                got = status.decode(msg.data)["SteerAngle"]
                if abs(got - angle) > 1e-9:
                    sys.exit(f"frame {i}: EPS_STATUS angle {got}, commanded {angle}")
                if crc8_j1850(msg.data[:7]) != msg.data[7]:
                    sys.exit(f"frame {i}: bad CRC from autodrive")
        finally:
            bus.shutdown()
        if echo.wait(timeout=10) != 0:
            sys.exit("autodrive can echo did not answer every frame")
        print(f"python-can joined canhub on port {port}: {n} commands sent, {n} answers decoded")
    finally:
        hub.terminate()
        hub.wait(timeout=10)


if __name__ == "__main__":
    main()
