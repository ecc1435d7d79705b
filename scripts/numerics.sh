#!/usr/bin/env bash
# Measures the numerical-stability figures of docs/numerics.md with the command line:
# renders the scenes of scenes/numerics/ through ./raja at 200x150 (RES=WxH to change) and
# prints the PSNR after the 2x2 box filter of ../shared/reference/README.md against the
# reference of each series (telescope k = 5, translation T = 0, scaling s = 1: csg-T0.raj).
# Needs Maven (the launcher builds the jar) and a JDK 17 (java runs the comparison program).
# Usage: scripts/numerics.sh [telescope|translation|scaling]...
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenes="$here/scenes/numerics"
res="${RES:-200x150}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The filtered PSNR of org.raja.golden.ImageMetrics, as a single-file program.
cat >"$work/Psnr.java" <<'JAVA'
import java.awt.image.BufferedImage;
import java.io.File;
import javax.imageio.ImageIO;

public class Psnr {
    static double block(BufferedImage img, int x, int y, int shift) {
        return (ch(img.getRGB(x, y), shift) + ch(img.getRGB(x + 1, y), shift) + ch(img.getRGB(x, y + 1), shift)
                + ch(img.getRGB(x + 1, y + 1), shift)) / 4.0;
    }

    static int ch(int rgb, int shift) {
        return (rgb >> shift) & 0xff;
    }

    public static void main(String[] args) throws Exception {
        BufferedImage ref = ImageIO.read(new File(args[0]));
        for (int i = 1; i < args.length; i++) {
            File f = new File(args[i]);
            if (!f.exists()) {
                System.out.println(f.getName() + "\tno image (the render failed)");
                continue;
            }
            BufferedImage img = ImageIO.read(f);
            int w = ref.getWidth() / 2;
            int h = ref.getHeight() / 2;
            double sum = 0;
            int max = 0;
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    for (int shift = 0; shift <= 16; shift += 8) {
                        double d = block(ref, 2 * x, 2 * y, shift) - block(img, 2 * x, 2 * y, shift);
                        sum += d * d;
                    }
                }
            }
            for (int y = 0; y < ref.getHeight(); y++) {
                for (int x = 0; x < ref.getWidth(); x++) {
                    for (int shift = 0; shift <= 16; shift += 8) {
                        max = Math.max(max, Math.abs(ch(ref.getRGB(x, y), shift) - ch(img.getRGB(x, y), shift)));
                    }
                }
            }
            double mse = sum / (3.0 * w * h);
            String psnr = mse == 0 ? "identical" : String.format("%.1f dB", 10 * Math.log10(255.0 * 255.0 / mse));
            System.out.println(f.getName() + "\t" + psnr + "\t(max difference " + max + "/255)");
        }
    }
}
JAVA

render() { # FILE -> PNG in $work; a failed render leaves no PNG and prints the error
    local png="$work/$(basename "$1" .raj).png"
    # the original's one ray per pixel and depth 5, as docs/numerics.md states
    if ! "$here/raja" render "$1" -o "$png" -r "$res" -q --sampler basic -d 5 2>"$work/err"; then
        echo "$(basename "$1"): the render failed: $(head -n 1 "$work/err")" >&2
    fi
    echo "$png"
}

series() { # TITLE REFERENCE FILE...
    local title="$1" ref="$2"
    shift 2
    echo "== $title ($res), filtered PSNR against $(basename "$ref")"
    local refpng imgs=()
    refpng="$(render "$ref")"
    for f in "$@"; do
        imgs+=("$(render "$f")")
    done
    java "$work/Psnr.java" "$refpng" "${imgs[@]}"
}

what=("$@")
[ ${#what[@]} -gt 0 ] || what=(telescope translation scaling)
for w in "${what[@]}"; do
    case "$w" in
        telescope)
            series "Telescope: unit sphere at D = 10^k" "$scenes/telescope-k5.raj" \
                "$scenes"/telescope-k{6,7,8,9,10,11,12}.raj ;;
        translation)
            series "csg.raj moved by (T, T, T)" "$scenes/csg-T0.raj" \
                "$scenes"/csg-T1e{3,6,9,12,15}.raj ;;
        scaling)
            series "csg.raj scaled by s" "$scenes/csg-T0.raj" \
                "$scenes"/csg-s1e{-6,-3,3,6,9}.raj ;;
        *) echo "unknown series $w (telescope, translation, scaling)" >&2; exit 2 ;;
    esac
done
