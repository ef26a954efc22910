#include "JsonNode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "Text.h"
#include "ompl_aatsipp/io/FormatError.h"

namespace ompl_aatsipp::io::detail
{
    namespace
    {
        /** JSON pointer escaping (RFC 6901). */
        std::string escapeKey(const std::string &key)
        {
            std::string out;
            for (char c : key)
                out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
            return out;
        }

        std::string describe(const Json &v)
        {
            std::string text = v.dump();
            if (text.size() > 40)
                text = text.substr(0, 37) + "...";
            if (v.is_null())
                return "null";
            return std::string(v.is_number() ? "number" : v.type_name()) + " " + text;
        }
    }

    namespace
    {
        /**
         * Refuses nesting deeper than kMaxJsonDepth before nlohmann builds the value, whose
         * printing and destruction recurse once per level. Brackets inside strings do not
         * count; unbalanced ones are left to the parser to report.
         */
        void requireShallow(const std::string &text, const std::string &file)
        {
            int depth = 0;
            std::size_t line = 1;
            bool inString = false, escaped = false;
            for (const char c : text)
            {
                if (c == '\n')
                    ++line;
                if (inString)
                {
                    if (escaped)
                        escaped = false;
                    else if (c == '\\')
                        escaped = true;
                    else if (c == '"')
                        inString = false;
                }
                else if (c == '"')
                    inString = true;
                else if (c == '[' || c == '{')
                {
                    if (++depth > kMaxJsonDepth)
                        throw FormatError(file, std::to_string(line),
                                          "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
                }
                else if (c == ']' || c == '}')
                    --depth;
            }
        }

        /** One open object or array while parsing: the keys seen so far, or the index of the next element. */
        struct OpenValue
        {
            bool object = false;
            std::set<std::string> keys;
            std::string key;
            std::size_t index = 0;
        };

        std::string pointerOf(const std::vector<OpenValue> &open)
        {
            std::string pointer;
            for (const OpenValue &v : open)
                pointer += "/" + (v.object ? escapeKey(v.key) : std::to_string(v.index));
            return pointer;
        }

        /** Parser callback that refuses a key an object already has (nlohmann would keep the last value). */
        class DuplicateKeys
        {
        public:
            explicit DuplicateKeys(const std::string &file) : file_(&file) {}

            bool operator()(int, nlohmann::detail::parse_event_t event, Json &parsed)
            {
                using Event = nlohmann::detail::parse_event_t;
                switch (event)
                {
                    case Event::object_start:
                    case Event::array_start:
                        open_.push_back({event == Event::object_start, {}, {}, 0});
                        break;
                    case Event::key:
                    {
                        OpenValue &top = open_.back();
                        top.key = parsed.get<std::string>();
                        if (!top.keys.insert(top.key).second)
                            throw FormatError(*file_, pointerOf(open_), "duplicate key \"" + top.key + "\"");
                        break;
                    }
                    case Event::object_end:
                    case Event::array_end:
                        open_.pop_back();
                        elementDone();
                        break;
                    case Event::value:
                        elementDone();
                        break;
                }
                return true;
            }

        private:
            void elementDone()
            {
                if (!open_.empty() && !open_.back().object)
                    ++open_.back().index;
            }

            const std::string *file_;
            std::vector<OpenValue> open_;
        };
    }

    double finiteForJson(double v, const std::string &field)
    {
        if (!std::isfinite(v))
            throw ScenarioError("cannot write " + field + " = " + formatNumber(v) + " to JSON: not finite");
        return v;
    }

    Json parseJson(const std::string &text, const std::string &file)
    {
        try
        {
            requireShallow(text, file);
            return Json::parse(text, DuplicateKeys(file));
        }
        catch (const Json::parse_error &e)
        {
            const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
            const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n');
            // nlohmann's message starts "[json.exception.parse_error.101] parse error at line L, column C: ".
            std::string what = e.what();
            const std::size_t at = what.find("column ");
            const std::size_t colon = at == std::string::npos ? std::string::npos : what.find(": ", at);
            if (colon != std::string::npos)
                what = what.substr(colon + 2);
            throw FormatError(file, std::to_string(line), "malformed JSON (" + what + ")");
        }
        catch (const Json::out_of_range &e)
        {
            // A number beyond double range ("1e400"); nlohmann gives no position, so the line is
            // that of the first occurrence of the quoted literal.
            std::string what = e.what();
            if (const std::size_t close = what.find("] "); what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
                what = what.substr(close + 2);
            std::string line;
            const std::size_t open = what.find('\''), end = what.rfind('\'');
            if (open != std::string::npos && end > open + 1)
                if (const std::size_t at = text.find(what.substr(open + 1, end - open - 1)); at != std::string::npos)
                    line = std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
            throw FormatError(file, line, "malformed JSON (" + what + ")");
        }
    }

    JsonNode::JsonNode(const Json &value, std::string pointer, const std::string &file)
      : value_(&value), pointer_(std::move(pointer)), file_(&file)
    {
    }

    void JsonNode::fail(const std::string &detail) const { throw FormatError(*file_, pointer_, detail); }

    void JsonNode::wrongType(const char *expected) const
    {
        fail(std::string("expected ") + expected + ", got " + describe(*value_));
    }

    void JsonNode::requireObject() const
    {
        if (!value_->is_object())
            wrongType("an object");
    }

    JsonNode JsonNode::at(const char *key) const
    {
        std::optional<JsonNode> n = find(key);
        if (!n)
            fail(std::string("missing required key \"") + key + "\"");
        return *n;
    }

    std::optional<JsonNode> JsonNode::find(const char *key) const
    {
        requireObject();
        const auto it = value_->find(key);
        if (it == value_->end())
            return std::nullopt;
        return JsonNode(*it, pointer_ + "/" + escapeKey(key), *file_);
    }

    JsonNode JsonNode::at(std::size_t index) const
    {
        size();
        return JsonNode((*value_)[index], pointer_ + "/" + std::to_string(index), *file_);
    }

    std::size_t JsonNode::size() const
    {
        if (!value_->is_array())
            wrongType("an array");
        return value_->size();
    }

    void JsonNode::allowOnly(std::initializer_list<const char *> keys) const
    {
        requireObject();
        for (const auto &item : value_->items())
            if (std::none_of(keys.begin(), keys.end(), [&](const char *k) { return item.key() == k; }))
                fail("unknown key \"" + item.key() + "\"");
    }

    double JsonNode::number() const
    {
        if (!value_->is_number())
            wrongType("a number");
        const double v = value_->get<double>();
        if (!std::isfinite(v))
            fail("expected a finite number, got " + describe(*value_));
        return v;
    }

    int JsonNode::integer() const
    {
        if (!value_->is_number_integer())
            wrongType("an integer");
        if (value_->is_number_unsigned() ? value_->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                                         : value_->get<std::int64_t>() < std::numeric_limits<int>::min() ||
                                               value_->get<std::int64_t>() > std::numeric_limits<int>::max())
            fail("integer " + value_->dump() + " is out of range");
        return value_->get<int>();
    }

    std::uint64_t JsonNode::unsignedInteger() const
    {
        if (!value_->is_number_integer() || (!value_->is_number_unsigned() && value_->get<std::int64_t>() < 0))
            wrongType("a non-negative integer");
        return value_->get<std::uint64_t>();
    }

    bool JsonNode::boolean() const
    {
        if (!value_->is_boolean())
            wrongType("a boolean");
        return value_->get<bool>();
    }

    std::string JsonNode::string() const
    {
        if (!value_->is_string())
            wrongType("a string");
        return value_->get<std::string>();
    }

    void JsonNode::requireHeader(const std::string &format, int version) const
    {
        const JsonNode f = at("format");
        if (f.string() != format)
            f.fail("expected \"" + format + "\", got \"" + f.string() + "\"");
        const JsonNode v = at("version");
        if (v.integer() != version)
            v.fail("unsupported version " + std::to_string(v.integer()) + ", this library reads version " +
                   std::to_string(version));
    }
}
