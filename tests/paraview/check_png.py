"""check_png.py FILE.png MIN_COLOURS MIN_COVERAGE [MIN_GREY]: the picture is not blank: at least
MIN_COLOURS distinct colours and at least MIN_COVERAGE (a fraction) of its pixels differ from the
background (the colour of the top-left corner) in the image's upper 70 % (the colour bar is below); with MIN_GREY, at least that fraction is the mid
grey of wall particles (r = g = b within 8, between 90 and 200), which no colour map here has.
Debian's python3 with python3-pil (matplotlib's dependency)."""
import sys

from PIL import Image

path, min_colours, min_coverage = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
min_grey = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
image = Image.open(path).convert("RGB")
pixels = list(image.getdata())
background = pixels[0]
colours = len(set(pixels))
upper = pixels[:image.size[0] * int(0.7 * image.size[1])]
coverage = sum(1 for p in upper if p != background) / len(upper)
grey = sum(1 for r, g, b in pixels if max(r, g, b) - min(r, g, b) <= 8 and 90 <= r <= 200) / len(pixels)
summary = (f"{path}: {image.size[0]}x{image.size[1]}, {colours} colours, {coverage:.1%} of the upper part not background, "
           f"{grey:.1%} wall grey")
if colours < min_colours or coverage < min_coverage or grey < min_grey:
    sys.exit(f"check_png.py: FAILED: {summary} (need {min_colours} colours, {min_coverage:.1%} covered, "
             f"{min_grey:.1%} grey)")
print(f"check_png.py: picture ok: {summary}")
