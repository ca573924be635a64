#!/bin/sh
# A calibrator that writes something that is not JSON (gyrorig's tests).
echo "writing garbage" >&2
printf '{"format": "gyrorig-calibration/1", "gyros": {' > "$1/calibration.json"
