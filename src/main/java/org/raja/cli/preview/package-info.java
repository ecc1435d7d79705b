/**
 * The live preview of {@code raja preview}: a loopback web server that renders a scene file in
 * passes from coarse to fine, streams each pass to a browser page, and renders again when the
 * file is saved or a control is changed.
 */
package org.raja.cli.preview;
