#include "XmlDocument.h"

#include <cmath>
#include <limits>
#include <utility>

#include "Text.h"
#include "ompl_aatsipp/io/FormatError.h"

namespace ompl_aatsipp::io::detail
{
    namespace
    {
        std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

        std::string notANumber(std::string_view s)
        {
            const auto v = parseDouble(s);
            return v ? "is not a finite number" : "is not a number";
        }

        std::string notAnInteger(std::string_view s) { return parseDouble(s) ? "is not an integer" : "is not a number"; }

        std::optional<int> smallInteger(std::string_view s)
        {
            const auto v = parseInteger(s);
            if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
                return std::nullopt;
            return static_cast<int>(*v);
        }

        std::optional<bool> parseBoolean(std::string_view s)
        {
            s = trim(s);
            if (s == "true" || s == "1")
                return true;
            if (s == "false" || s == "0")
                return false;
            return std::nullopt;
        }
    }

    XmlDocument::XmlDocument(std::string path) : path_(std::move(path))
    {
        const std::string text = readFile(path_);
        if (doc_.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            throw FormatError(path_, std::to_string(doc_.ErrorLineNum()),
                              std::string("malformed XML (") + doc_.ErrorName() + ")");
        const tinyxml2::XMLElement *root = doc_.RootElement();
        if (root == nullptr)
            throw FormatError(path_, "", "no XML element found");
        if (std::string_view(root->Name()) != "root")
            fail(*root, "the top element is <" + std::string(root->Name()) + ">, expected <root>");
    }

    void XmlDocument::fail(const tinyxml2::XMLElement &at, const std::string &detail) const
    {
        throw FormatError(path_, std::to_string(at.GetLineNum()), detail);
    }

    const tinyxml2::XMLElement *XmlDocument::find(const tinyxml2::XMLElement &parent, const char *name) const
    {
        const tinyxml2::XMLElement *e = parent.FirstChildElement(name);
        if (e != nullptr && e->NextSiblingElement(name) != nullptr)
            fail(*e->NextSiblingElement(name), "<" + std::string(name) + "> appears more than once in <" +
                                                   parent.Name() + ">");
        return e;
    }

    const tinyxml2::XMLElement &XmlDocument::require(const tinyxml2::XMLElement &parent, const char *name) const
    {
        const tinyxml2::XMLElement *e = find(parent, name);
        if (e == nullptr)
            fail(parent, "<" + std::string(parent.Name()) + "> has no <" + name + "> element");
        return *e;
    }

    std::string XmlDocument::text(const tinyxml2::XMLElement &e) const
    {
        return std::string(trim(e.GetText() == nullptr ? "" : e.GetText()));
    }

    double XmlDocument::number(const tinyxml2::XMLElement &e) const
    {
        const std::string t = text(e);
        const auto v = parseFiniteDouble(t);
        if (!v)
            fail(e, "<" + std::string(e.Name()) + "> = " + quoted(t) + " " + notANumber(t));
        return *v;
    }

    int XmlDocument::integer(const tinyxml2::XMLElement &e) const
    {
        const std::string t = text(e);
        const auto v = smallInteger(t);
        if (!v)
            fail(e, "<" + std::string(e.Name()) + "> = " + quoted(t) + " " + notAnInteger(t));
        return *v;
    }

    bool XmlDocument::boolean(const tinyxml2::XMLElement &e) const
    {
        const std::string t = text(e);
        const auto v = parseBoolean(t);
        if (!v)
            fail(e, "<" + std::string(e.Name()) + "> = " + quoted(t) + " is not a boolean (true or false)");
        return *v;
    }

    Attributes::Attributes(const XmlDocument &doc, const tinyxml2::XMLElement &element, std::string context,
                           const tinyxml2::XMLElement *defaults)
      : doc_(doc), element_(element), context_(std::move(context)), defaults_(defaults)
    {
    }

    Attributes::Found Attributes::lookup(const char *name) const
    {
        static const std::string defaultsContext = "<defaultparameters>";
        if (const char *v = element_.Attribute(name))
            return {v, &element_, &context_};
        if (defaults_ != nullptr)
            if (const char *v = defaults_->Attribute(name))
                return {v, defaults_, &defaultsContext};
        return {};
    }

    Attributes::Found Attributes::require(const char *name) const
    {
        Found f = lookup(name);
        if (f.value == nullptr)
            fail("missing required attribute " + quoted(name));
        return f;
    }

    void Attributes::fail(const std::string &detail) const { doc_.fail(element_, context_ + ": " + detail); }

    void Attributes::failValue(const char *name, const std::string &problem) const
    {
        const Found f = require(name);
        doc_.fail(*f.owner, *f.context + ": attribute " + quoted(name) + " = " + quoted(f.value) + " " + problem);
    }

    std::optional<std::string> Attributes::optionalText(const char *name) const
    {
        const Found f = lookup(name);
        return f.value == nullptr ? std::nullopt : std::optional<std::string>(std::string(trim(f.value)));
    }

    std::string Attributes::text(const char *name) const { return std::string(trim(require(name).value)); }

    double Attributes::parseNumber(const char *name, const Found &f) const
    {
        const auto v = parseFiniteDouble(f.value);
        if (!v)
            failValue(name, notANumber(f.value));
        return *v;
    }

    std::optional<double> Attributes::optionalNumber(const char *name) const
    {
        const Found f = lookup(name);
        if (f.value == nullptr)
            return std::nullopt;
        return parseNumber(name, f);
    }

    double Attributes::number(const char *name) const { return parseNumber(name, require(name)); }

    double Attributes::number(const char *name, double fallback) const
    {
        return optionalNumber(name).value_or(fallback);
    }

    int Attributes::integer(const char *name) const
    {
        const Found f = require(name);
        const auto v = smallInteger(f.value);
        if (!v)
            failValue(name, notAnInteger(f.value));
        return *v;
    }

    std::optional<bool> Attributes::optionalBoolean(const char *name) const
    {
        const Found f = lookup(name);
        if (f.value == nullptr)
            return std::nullopt;
        const auto v = parseBoolean(f.value);
        if (!v)
            failValue(name, "is not a boolean (true or false)");
        return v;
    }
}
