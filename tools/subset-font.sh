#!/usr/bin/env bash
# Makes core/assets/fonts/HypercamSans.ttf, the one font of the demo (labels in the tiny-skia
# renderer and the whole egui UI), from Debian's DejaVu Sans (package fonts-dejavu-core).
#
# Subsetting keeps what a camera/quaternion lecture writes (ASCII, Latin-1 signs, Greek,
# super/subscripts, arrows and maths operators) and drops hinting: ~750 KB becomes ~42 KB of
# wasm. It also drops the OpenType layout tables (GSUB, GPOS, GDEF, MATH): no renderer of the
# demo kerns or substitutes (the tiny-skia one sets glyphs at their advance widths, the SVG asks
# the browser not to kern), so egui must not either, and without them egui's shaper (harfrust)
# builds a trivial plan for each string: a drag's new numbers cost half the text layout. Run once by a developer (needs `pip install fonttools`); the result is committed, so
# neither the build nor CI runs this.
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
out=core/assets/fonts/HypercamSans.ttf
unicodes="U+0020-007E,U+00A0-00BF,U+00D7,U+00F7,U+0391-03A9,U+03B1-03C9,U+03D1,U+03D5,\
U+2010-2027,U+2030-2033,U+2070-209C,U+2190-2195,U+21D2,U+21D4,U+2200-2248,U+2260-2265,\
U+22A5,U+22C5,U+2016,U+25A0-25CF,U+2713,U+2717"
pyftsubset "$src" --unicodes="$unicodes" --output-file="$out" \
  --no-hinting --desubroutinize --layout-features='' --drop-tables+=GSUB,GPOS,GDEF,MATH --name-IDs='*' --name-legacy
ls -l "$out"
