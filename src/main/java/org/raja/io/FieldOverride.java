package org.raja.io;

import java.util.List;
import java.util.function.Supplier;
import org.raja.RGB;
import org.raja.solid.DirectedGraph;

/** An {@link ObjectReader} that gives one number field a set value, whatever the file says. */
final class FieldOverride implements ObjectReader {
    private final ObjectReader in;
    private final String field;
    private final double value;

    FieldOverride(ObjectReader in, String field, double value) {
        this.in = in;
        this.field = field;
        this.value = value;
    }

    @Override
    public String label() {
        return in.label();
    }

    @Override
    public Position position() {
        return in.position();
    }

    @Override
    public boolean has(String f) {
        return f.equals(field) || in.has(f);
    }

    @Override
    public Position position(String f) {
        return f.equals(field) ? in.position() : in.position(f);
    }

    @Override
    public double number(String f) {
        return f.equals(field) ? value : in.number(f);
    }

    @Override
    public int integer(String f) {
        return f.equals(field) ? (int) value : in.integer(f);
    }

    @Override
    public <U> U object(String f, Class<U> expected) {
        return in.object(f, expected);
    }

    @Override
    public RGB colourOrGrey(String f, RGB defaultValue) {
        return in.colourOrGrey(f, defaultValue);
    }

    @Override
    public <U> List<U> list(String f, Class<U> expected) {
        return in.list(f, expected);
    }

    @Override
    public <U> DirectedGraph<U> graph(String f, Class<U> expected) {
        return in.graph(f, expected);
    }

    @Override
    public double[] numbers() {
        return in.numbers();
    }

    @Override
    public <U> U build(Supplier<U> constructor) {
        return in.build(constructor);
    }
}
