#!/bin/bash
# The reproduction campaign: bash reproduction/run.sh [--quick] [--only NAME] [--out DIR] ...
# (reproduction/README.md; --help for every option). Debian's python3 + numpy + matplotlib.
exec /usr/bin/python3 "$(dirname "$(readlink -f "$0")")/campaign.py" "$@"
