// The reader and writer declared in json.hpp: a recursive-descent parser over one line.
#include "json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace json {

const Value &Value::operator[](const std::string &key) const {
    static const Value null_value;
    if (kind != Kind::Object) return null_value;
    auto it = fields.find(key);
    return it == fields.end() ? null_value : it->second;
}

namespace {

struct Parser {
    const std::string &s;
    size_t i = 0;

    [[noreturn]] void fail(const char *what) const {
        throw std::runtime_error(std::string(what) + " at byte " + std::to_string(i));
    }
    void skip() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    }
    bool eat(char c) {
        skip();
        if (i < s.size() && s[i] == c) {
            ++i;
            return true;
        }
        return false;
    }
    void literal(const char *word) {
        for (const char *p = word; *p; ++p, ++i)
            if (i >= s.size() || s[i] != *p) fail("bad literal");
    }
    std::string string_body() {
        std::string out;
        while (true) {
            if (i >= s.size()) fail("unterminated string");
            char c = s[i++];
            if (c == '"') return out;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i >= s.size()) fail("bad escape");
            char e = s[i++];
            switch (e) {
                case 'n': out += '\n'; break;
                case 't': out += '\t'; break;
                case 'r': out += '\r'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'u': {
                    if (i + 4 > s.size()) fail("bad \\u escape");
                    unsigned code = std::stoul(s.substr(i, 4), nullptr, 16);
                    i += 4;
                    if (code < 0x80) {
                        out += char(code);
                    } else if (code < 0x800) {
                        out += char(0xC0 | (code >> 6));
                        out += char(0x80 | (code & 0x3F));
                    } else {
                        out += char(0xE0 | (code >> 12));
                        out += char(0x80 | ((code >> 6) & 0x3F));
                        out += char(0x80 | (code & 0x3F));
                    }
                    break;
                }
                default: out += e;
            }
        }
    }
    Value value() {
        skip();
        if (i >= s.size()) fail("unexpected end");
        Value v;
        char c = s[i];
        if (c == '{') {
            ++i;
            v.kind = Value::Kind::Object;
            if (eat('}')) return v;
            do {
                if (!eat('"')) fail("expected a key");
                std::string key = string_body();
                if (!eat(':')) fail("expected ':'");
                v.fields[key] = value();
            } while (eat(','));
            if (!eat('}')) fail("expected '}'");
        } else if (c == '[') {
            ++i;
            v.kind = Value::Kind::Array;
            if (eat(']')) return v;
            do {
                v.items.push_back(value());
            } while (eat(','));
            if (!eat(']')) fail("expected ']'");
        } else if (c == '"') {
            ++i;
            v.kind = Value::Kind::String;
            v.text = string_body();
        } else if (c == 't') {
            literal("true");
            v.kind = Value::Kind::Bool;
            v.boolean = true;
        } else if (c == 'f') {
            literal("false");
            v.kind = Value::Kind::Bool;
        } else if (c == 'n') {
            literal("null");
        } else {
            const char *start = s.c_str() + i;
            char *end = nullptr;
            v.number = std::strtod(start, &end);
            if (end == start) fail("bad number");
            v.kind = Value::Kind::Number;
            i += size_t(end - start);
        }
        return v;
    }
};

}  // namespace

Value parse(const std::string &text) {
    Parser p{text};
    Value v = p.value();
    p.skip();
    if (p.i != text.size()) p.fail("trailing text");
    return v;
}

std::string quote(const std::string &text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string number(double x) {
    if (!std::isfinite(x)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

}  // namespace json
