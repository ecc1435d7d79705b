package org.raja.renderer;

import java.util.Objects;

/**
 * An invalid sampler setting given to {@link Samplers#parse}: which setting was wrong and,
 * in the message, why (without naming an option, so that a command line can put its own
 * option name in front).
 */
public final class SamplerSettingException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    /** The settings of {@link Samplers#parse}. */
    public enum Setting {
        /** The sampler's name. */
        NAME,
        /** The supersampling level. */
        LEVEL,
        /** The adaptive sampler's threshold. */
        THRESHOLD
    }

    private final Setting setting;

    /**
     * @param setting the setting that was wrong
     * @param message why
     */
    public SamplerSettingException(Setting setting, String message) {
        super(message);
        this.setting = Objects.requireNonNull(setting, "setting");
    }

    /** @return the setting that was wrong */
    public Setting getSetting() {
        return setting;
    }
}
