#!/bin/sh
# Says whether the folder it was handed holds the recording (gyrorig's tests), then fails so
# that the reason, with this line, shows in criteria.csv.
if [ -f "$1/recording.csv" ]; then echo "handed the seed's folder"; else echo "handed '$1'"; fi >&2
exit 3
