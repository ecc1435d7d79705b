package org.raja.tile;

import java.awt.image.DataBuffer;
import org.raja.image.FloatRaster;

/** The limits a tile and a merge are held to before a pixel is decoded or allocated: pixels and heap. */
final class TileLimits {
    private TileLimits() {
    }

    /** Refuses a size beyond {@link FloatRaster#MAX_PIXELS}. */
    static void checkPixels(String what, long w, long h) {
        if (w * h > FloatRaster.MAX_PIXELS) {
            throw new BadTileException(what + " " + w + "x" + h + " exceeds " + FloatRaster.MAX_PIXELS + " pixels");
        }
    }

    /** Refuses an allocation the heap cannot hold (with a margin), before it is tried. */
    static void checkHeap(String what, long bytes) {
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        if (bytes + (16L << 20) > free) {
            throw new BadTileException(what + " need about " + ((bytes >> 20) + 1) + " MB, more than the "
                    + (free >> 20) + " MB the heap has free (raise -Xmx)");
        }
    }

    /** The bytes of one pixel of a sample model (8 when unknown: 16-bit RGBA). */
    static int bytesPerPixel(java.awt.image.SampleModel sm) {
        if (sm == null) {
            return 8;
        }
        return Math.max(1, sm.getNumDataElements() * DataBuffer.getDataTypeSize(sm.getDataType()) / 8);
    }
}
