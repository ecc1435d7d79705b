/**
 * Output files: how Raja writes any file ({@link org.raja.file.TargetFile}: links, devices,
 * modes, atomic replacement, temporary files) and the reasons of I/O failures; uses only the JDK.
 */
package org.raja.file;
